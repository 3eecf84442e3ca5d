#pragma once
// Picks, for each view, the views it is matched against: those sharing the most sparse
// points, weighted by how well the triangulation angle between the two cameras suits stereo
// (too small: no depth resolution; too large: the surfaces look different).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::densify {

struct NeighbourOptions {
    int count = 4;                 // neighbours per view
    double minAngleDegrees = 1.0;  // views with a smaller median triangulation angle are skipped
    double bestAngleDegrees = 10;  // angles below this are down-weighted linearly
    double maxAngleDegrees = 45;   // views with a larger median angle are skipped
};

// points[v]: ids of the sparse points view v observes (sorted); centres/positions give the
// angles. pointPosition(id) is looked up through `positions` (same order as `pointIds`).
struct SparseVisibility {
    std::vector<std::vector<uint64_t>> pointsOfView;        // sorted ids per view
    std::vector<uint64_t> pointIds;                         // sorted, all points
    std::vector<Eigen::Vector3d> positions;                 // parallel to pointIds
};

// Neighbour lists (best first) for every view.
std::vector<std::vector<size_t>> selectNeighbours(const std::vector<ibr::Camera>& cameras,
                                                  const SparseVisibility& sparse,
                                                  const NeighbourOptions& options);

}  // namespace tessera::densify
