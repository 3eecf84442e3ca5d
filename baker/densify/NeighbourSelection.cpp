#include "densify/NeighbourSelection.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

namespace tessera::densify {

namespace {

// Median angle (degrees) at the shared points between the rays from the two centres.
double medianAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const std::vector<uint64_t>& shared, const SparseVisibility& sparse) {
    std::vector<double> angles;
    angles.reserve(shared.size());
    for (uint64_t id : shared) {
        auto it = std::lower_bound(sparse.pointIds.begin(), sparse.pointIds.end(), id);
        const Eigen::Vector3d& p = sparse.positions[static_cast<size_t>(it - sparse.pointIds.begin())];
        const Eigen::Vector3d ra = (a - p).normalized(), rb = (b - p).normalized();
        angles.push_back(std::acos(std::clamp(ra.dot(rb), -1.0, 1.0)) * 180 / std::numbers::pi);
    }
    if (angles.empty()) return 0;
    std::nth_element(angles.begin(), angles.begin() + static_cast<long>(angles.size() / 2), angles.end());
    return angles[angles.size() / 2];
}

}  // namespace

std::vector<std::vector<size_t>> selectNeighbours(const std::vector<ibr::Camera>& cameras,
                                                  const SparseVisibility& sparse,
                                                  const NeighbourOptions& options) {
    const size_t n = cameras.size();
    std::vector<std::vector<size_t>> result(n);
    for (size_t r = 0; r < n; ++r) {
        std::vector<std::pair<double, size_t>> scored;
        for (size_t s = 0; s < n; ++s) {
            if (s == r) continue;
            std::vector<uint64_t> shared;
            std::set_intersection(sparse.pointsOfView[r].begin(), sparse.pointsOfView[r].end(),
                                  sparse.pointsOfView[s].begin(), sparse.pointsOfView[s].end(),
                                  std::back_inserter(shared));
            if (shared.size() < 8) continue;  // too few to trust the overlap
            const double angle =
                medianAngle(cameras[r].centre(), cameras[s].centre(), shared, sparse);
            if (angle < options.minAngleDegrees || angle > options.maxAngleDegrees) continue;
            const double weight = std::min(1.0, angle / options.bestAngleDegrees);
            scored.push_back({static_cast<double>(shared.size()) * weight, s});
        }
        std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
            return a.first != b.first ? a.first > b.first : a.second < b.second;
        });
        for (size_t k = 0; k < scored.size() && k < static_cast<size_t>(options.count); ++k)
            result[r].push_back(scored[k].second);
    }
    return result;
}

}  // namespace tessera::densify
