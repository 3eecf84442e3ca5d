#pragma once
// Picks, for each view, the views it is matched against: those sharing the most sparse
// points, weighted by how well the triangulation angle between the two cameras suits stereo
// (too small: no depth resolution; too large: the surfaces look different).
//
// Only the views whose camera centres are nearest are compared: a view shares points with
// the views near it, and comparing every pair costs time quadratic in the views and needs
// every view's points at hand. The views' points are loaded on demand and a few dozen kept
// (the views are visited along a space-filling curve, so consecutive views' candidates are
// mostly the same views): memory does not grow with the capture.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"

namespace tessera::densify {

struct NeighbourOptions {
    int count = 4;                 // neighbours per view
    double minAngleDegrees = 1.0;  // views with a smaller median triangulation angle are skipped
    double bestAngleDegrees = 10;  // angles below this are down-weighted linearly
    double maxAngleDegrees = 45;   // views with a larger median angle are skipped
    // Views compared with each view: its nearest by camera centre (every other view when
    // there are at most this many others, or when 0).
    int candidates = 32;
};

// The sparse points a view observes: ids sorted and unique, positions parallel to them.
struct ViewPoints {
    std::vector<uint64_t> ids;
    std::vector<Eigen::Vector3d> positions;
};
using ViewPointsLoader = std::function<Result<ViewPoints>(size_t view)>;

// Neighbour lists (best first) for every view; a loader error is returned as it is.
Result<std::vector<std::vector<size_t>>> selectNeighbours(const std::vector<ibr::Camera>& cameras,
                                                          const ViewPointsLoader& load,
                                                          const NeighbourOptions& options);

}  // namespace tessera::densify
