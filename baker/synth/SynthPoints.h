#pragma once
// A sparse point cloud imitating multi-view stereo, not the truth. Candidate surface points
// are taken on a jittered pixel grid of every input view; a point is kept where the image is
// textured (local contrast above a threshold), the material is one MVS reconstructs (the
// recipe's mvsReliability: ~0 for foliage and paint), the surface is not seen at a grazing
// angle, and at least two input views see it un-occluded (ray cast). Each kept point gets a
// consistent 3D perturbation (plus, for ~1.5 % of points, a gross outlier shift along the
// ray), and its observations get independent pixel noise.

#include <cstdint>
#include <vector>

#include "colmap/ColmapModel.h"
#include "synth/SynthCameras.h"
#include "synth/SynthRender.h"
#include "tessera/core/Progress.h"

namespace tessera::synth {

struct PointCloudOptions {
    double gridSpacingPx = 8;       // at 960 px wide; scaled with the image width
    double contrastThreshold = 5;   // std of 8-bit luminance in a 7x7 window
    double pixelNoise = 0.4;        // sigma of observation noise, pixels
    double positionNoise = 0.0015;  // sigma of the 3D perturbation, metres per metre of depth
    double outlierFraction = 0.015;
    double minGrazingCos = 0.2;  // |cos| between the view ray and the surface normal
};

struct PointCloudStats {
    size_t points = 0;
    size_t observations = 0;
    size_t outliers = 0;
    std::vector<uint64_t> outlierIds;
};

// Fills model.points and every image's observations (images must already be in the model
// with ids 1..views.size(), in the order of `views`). Deterministic, whatever the threads.
PointCloudStats makePointCloud(const SynthScene& scene, const std::vector<SynthView>& views,
                               const std::vector<ViewRender>& renders,
                               const PointCloudOptions& options, uint64_t seed,
                               colmap::Model& model, Progress* progress = nullptr);

}  // namespace tessera::synth
