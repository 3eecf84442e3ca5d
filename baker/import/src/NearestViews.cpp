#include "import/NearestViews.h"

#include <algorithm>
#include <utility>

namespace tessera::baker {

std::vector<std::vector<int>> nearestViews(std::span<const Eigen::Vector3d> centres, int k) {
    const int n = static_cast<int>(centres.size());
    if (k <= 0) k = n <= 31 ? n - 1 : 30;
    std::vector<std::vector<int>> out(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        std::vector<std::pair<double, int>> byDistance;
        const Eigen::Vector3d& c = centres[static_cast<size_t>(j)];
        for (int i = 0; i < n; ++i)
            if (i != j) byDistance.push_back({(centres[static_cast<size_t>(i)] - c).norm(), i});
        // Only the K nearest are needed: partial sort, the same order (pairs compare fully).
        const auto kept = std::min<size_t>(static_cast<size_t>(k), byDistance.size());
        std::partial_sort(byDistance.begin(), byDistance.begin() + static_cast<long>(kept), byDistance.end());
        for (size_t m = 0; m < kept; ++m) out[static_cast<size_t>(j)].push_back(byDistance[m].second);
        std::sort(out[static_cast<size_t>(j)].begin(), out[static_cast<size_t>(j)].end());
    }
    return out;
}

}  // namespace tessera::baker
