#pragma once
// Fronto-parallel plane-sweep stereo: for a reference view, depth hypotheses uniform in
// inverse depth over its sparse depth range; at each, every neighbour is warped onto the
// reference by the plane's homography and compared with a windowed ZNCC. The per-pixel
// cost aggregates the best neighbours (robust to occlusion); the best depth is refined to
// sub-step precision by a parabola through its neighbouring scores.

#include <vector>

#include "densify/DepthMap.h"

namespace tessera::densify {

struct SweepOptions {
    int windowRadius = 3;         // ZNCC window (2r+1)^2
    double disparityStep = 1.5;   // pixels of disparity between hypotheses (widest neighbour)
    int minDepths = 32;           // bounds on the number of hypotheses
    int maxDepths = 128;
    int bestNeighbours = 2;       // the score averages the best this many neighbours' ZNCC
    float minScore = 0.5f;        // depths with a lower aggregated ZNCC are dropped
    float minTextureStd = 0.01f;  // windows flatter than this (grey std, 0..1) get no depth
};

// Number of depth hypotheses for a view: disparityStep pixels of disparity per step in its
// widest-baseline neighbour, clamped to the options' bounds.
int depthCount(const StereoView& ref, const std::vector<StereoView>& views, const SweepOptions& options);

// The depth map of views[refIndex] against its neighbours.
DepthMap sweepDepth(const std::vector<StereoView>& views, size_t refIndex,
                    const SweepOptions& options);

}  // namespace tessera::densify
