#include "densify/NeighbourSelection.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <memory>
#include <numbers>
#include <unordered_map>

#include "import/NearestViews.h"
#include "shard/SpatialOrder.h"

namespace tessera::densify {

namespace {

// Views' points, the most recently used `capacity` of them.
class ViewPointsCache {
public:
    ViewPointsCache(const ViewPointsLoader& load, size_t capacity) : m_load(load), m_capacity(capacity) {}

    Result<std::shared_ptr<const ViewPoints>> get(size_t view) {
        if (auto it = m_index.find(view); it != m_index.end()) {
            m_order.splice(m_order.begin(), m_order, it->second);
            return it->second->second;
        }
        TESSERA_TRY(ViewPoints points, m_load(view));
        m_order.emplace_front(view, std::make_shared<const ViewPoints>(std::move(points)));
        m_index[view] = m_order.begin();
        if (m_order.size() > m_capacity) {
            m_index.erase(m_order.back().first);
            m_order.pop_back();
        }
        return m_order.front().second;
    }

private:
    using Entry = std::pair<size_t, std::shared_ptr<const ViewPoints>>;
    const ViewPointsLoader& m_load;
    size_t m_capacity;
    std::list<Entry> m_order;  // most recent first
    std::unordered_map<size_t, std::list<Entry>::iterator> m_index;
};

// The number of points both views observe and the median angle (degrees) at them between
// the rays from the two centres.
std::pair<size_t, double> sharedPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const ViewPoints& pa,
                                       const ViewPoints& pb, std::vector<double>& angles) {
    angles.clear();
    size_t i = 0, j = 0;
    while (i < pa.ids.size() && j < pb.ids.size()) {
        if (pa.ids[i] < pb.ids[j]) {
            ++i;
        } else if (pb.ids[j] < pa.ids[i]) {
            ++j;
        } else {
            const Eigen::Vector3d& p = pa.positions[i];
            const Eigen::Vector3d ra = (a - p).normalized(), rb = (b - p).normalized();
            angles.push_back(std::acos(std::clamp(ra.dot(rb), -1.0, 1.0)) * 180 / std::numbers::pi);
            ++i, ++j;
        }
    }
    if (angles.empty()) return {0, 0.0};
    std::nth_element(angles.begin(), angles.begin() + static_cast<long>(angles.size() / 2), angles.end());
    return {angles.size(), angles[angles.size() / 2]};
}

}  // namespace

Result<std::vector<std::vector<size_t>>> selectNeighbours(const std::vector<ibr::Camera>& cameras,
                                                          const ViewPointsLoader& load,
                                                          const NeighbourOptions& options) {
    const size_t n = cameras.size();
    std::vector<Eigen::Vector3d> centres;
    for (const ibr::Camera& c : cameras) centres.push_back(c.centre());
    const int others = std::max<int>(1, static_cast<int>(n) - 1);
    const int k = options.candidates <= 0 ? others : std::min(options.candidates, others);
    const auto candidates = baker::nearestViews(centres, k);
    ViewPointsCache cache(load, 2 * static_cast<size_t>(k) + 2);
    std::vector<std::vector<size_t>> result(n);
    std::vector<double> angles;
    for (size_t r : baker::spatialOrder(centres)) {
        TESSERA_TRY(const auto points, cache.get(r));
        std::vector<std::pair<double, size_t>> scored;
        for (int candidate : candidates[r]) {  // sorted by index: the order of a scan over all views
            const auto s = static_cast<size_t>(candidate);
            TESSERA_TRY(const auto other, cache.get(s));
            const auto [shared, angle] = sharedPoints(centres[r], centres[s], *points, *other, angles);
            if (shared < 8) continue;  // too few to trust the overlap
            if (angle < options.minAngleDegrees || angle > options.maxAngleDegrees) continue;
            const double weight = std::min(1.0, angle / options.bestAngleDegrees);
            scored.push_back({static_cast<double>(shared) * weight, s});
        }
        std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
            return a.first != b.first ? a.first > b.first : a.second < b.second;
        });
        for (size_t m = 0; m < scored.size() && m < static_cast<size_t>(options.count); ++m)
            result[r].push_back(scored[m].second);
    }
    return result;
}

}  // namespace tessera::densify
