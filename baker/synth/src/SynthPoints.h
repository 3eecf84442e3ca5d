#pragma once
// A sparse point cloud imitating multi-view stereo, not the truth. Candidate surface points
// are taken on a jittered pixel grid of every input view; a point is kept where the image is
// textured (local contrast above a threshold), the material is one MVS reconstructs (the
// recipe's mvsReliability: ~0 for foliage and paint), the surface is not seen at a grazing
// angle, and at least two input views see it un-occluded (ray cast). Each kept point gets a
// consistent 3D perturbation (plus, for ~1.5 % of points, a gross outlier shift along the
// ray), and its observations get independent pixel noise.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "SynthCameras.h"
#include "synth/SynthRender.h"

namespace tessera::synth {

struct PointCloudOptions {
    double gridSpacingPx = 8;       // at 960 px wide; scaled with the image width
    double contrastThreshold = 5;   // std of 8-bit luminance in a 7x7 window
    double pixelNoise = 0.4;        // sigma of observation noise, pixels
    double positionNoise = 0.0015;  // sigma of the 3D perturbation, metres per metre of depth
    double outlierFraction = 0.015;
    double minGrazingCos = 0.2;  // |cos| between the view ray and the surface normal
};

// A kept point, before it has an id.
struct PointCandidate {
    Eigen::Vector3d position;  // perturbed
    std::array<uint8_t, 3> colour{};
    bool outlier = false;
    std::vector<std::pair<uint32_t, Eigen::Vector2d>> observations;  // view index, pixel
    double error = 0;  // mean observation noise, pixels
};

// The candidates of input views first .. first + renders.size() - 1, one list per view, each
// in grid order (rows, then columns). A view's are sampled from its own render and every
// view's camera; each grid cell has its own random stream, so the cells are sampled in
// parallel (TBB) and the result does not depend on the threads or on which views are
// sampled together.
std::vector<std::vector<PointCandidate>> samplePoints(const SynthScene& scene,
                                                      const std::vector<SynthView>& views,
                                                      std::span<const ViewRender> renders,
                                                      size_t first,
                                                      const PointCloudOptions& options,
                                                      uint64_t seed);

}  // namespace tessera::synth
