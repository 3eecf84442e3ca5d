#include "tessera/ibr/ViewIndex.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace tessera::ibr {

namespace {

// nanoflann's view of the centres: the tree's points, by tree index. It points at the
// vectors' heap buffers, not at the vectors, so that moving a ViewIndex keeps it valid.
struct CentreCloud {
    const ViewPose* poses = nullptr;
    const uint32_t* finite = nullptr;
    size_t count = 0;

    size_t kdtree_get_point_count() const { return count; }
    double kdtree_get_pt(size_t i, size_t dim) const { return poses[finite[i]].centre[Eigen::Index(dim)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CentreCloud>,
                                                   CentreCloud, 3, uint32_t>;

}  // namespace

struct ViewIndex::Tree {
    CentreCloud cloud;  // before `index`, which keeps a reference to it
    KdTree index;

    Tree(const std::vector<ViewPose>& poses, const std::vector<uint32_t>& finite)
        : cloud{poses.data(), finite.data(), finite.size()}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(8)) {}
};

ViewIndex::ViewIndex() = default;
ViewIndex::ViewIndex(ViewIndex&&) noexcept = default;
ViewIndex& ViewIndex::operator=(ViewIndex&&) noexcept = default;
ViewIndex::~ViewIndex() = default;

ViewIndex::ViewIndex(std::span<const ViewPose> views) : m_poses(views.begin(), views.end()) {
    for (size_t v = 0; v < m_poses.size(); ++v)
        if (m_poses[v].centre.allFinite()) m_finite.push_back(uint32_t(v));
    if (!m_finite.empty()) m_tree = std::make_unique<Tree>(m_poses, m_finite);
}

void ViewIndex::nearest(const Eigen::Vector3d& point, size_t count, std::vector<uint32_t>& indices,
                        std::vector<double>& squaredDistances) const {
    indices.clear();
    squaredDistances.clear();
    if (!m_tree || count == 0) return;
    count = std::min(count, m_finite.size());
    indices.resize(count);
    squaredDistances.resize(count);
    const size_t found = m_tree->index.knnSearch(point.data(), count, indices.data(), squaredDistances.data());
    indices.resize(found);
    squaredDistances.resize(found);
    for (auto& i : indices) i = m_finite[i];
}

std::vector<int> ViewIndex::select(const ViewPose& novel, const ViewSelectionOptions& options,
                                   const std::function<bool(int)>& usable) const {
    if (options.count <= 0 || !m_tree) return {};
    // Every distance from a non-finite centre is NaN or infinite, so selectViews rejects
    // every view: nothing to search.
    if (!novel.centre.allFinite()) return {};
    const double scale = options.distanceScale > 0 ? options.distanceScale : 1.0;
    std::vector<uint32_t> indices;
    std::vector<double> squared;
    size_t look = size_t(std::max(options.count, 1)) * 4;
    for (;;) {
        nearest(novel.centre, look, indices, squared);
        std::vector<std::pair<double, int>> scored;
        for (uint32_t v : indices) {
            if (usable && !usable(int(v))) continue;
            const double s = viewScore(novel, m_poses[v], options);
            if (std::isfinite(s)) scored.emplace_back(s, int(v));
        }
        std::sort(scored.begin(), scored.end());  // (score, index), as selectViews
        bool all = indices.size() >= m_finite.size();
        if (!all && int(scored.size()) >= options.count) {
            // Every view not looked at is at least this far away, so scores at least this
            // much (the angle term is >= 0). A margin of a few ulps guards the tree's own
            // distance arithmetic against Eigen's norm at an exact tie.
            const double farthest = (m_poses[indices.back()].centre - novel.centre).norm();
            const double bound = farthest / scale * (1.0 - 1e-12);
            if (scored[size_t(options.count) - 1].first < bound) all = true;
        }
        if (all) {
            std::vector<int> out;
            for (size_t i = 0; i < scored.size() && int(i) < options.count; ++i) out.push_back(scored[i].second);
            return out;
        }
        look *= 4;
    }
}

double ViewIndex::medianSpacing() const {
    std::vector<double> nearestOther;
    std::vector<uint32_t> indices;
    std::vector<double> squared;
    for (uint32_t v : m_finite) {
        // The two nearest are the view itself and its nearest other view, in either order
        // when they coincide (distance 0 both ways).
        nearest(m_poses[v].centre, 2, indices, squared);
        for (size_t i = 0; i < indices.size(); ++i)
            if (indices[i] != v) {
                nearestOther.push_back((m_poses[indices[i]].centre - m_poses[v].centre).norm());
                break;
            }
    }
    if (nearestOther.empty()) return 1.0;
    const auto mid = nearestOther.begin() + std::ptrdiff_t(nearestOther.size() / 2);
    std::nth_element(nearestOther.begin(), mid, nearestOther.end());
    return *mid > 0 ? *mid : 1.0;
}

double ViewIndex::medianNeighbourTurn(int neighbours) const {
    if (neighbours <= 0) return 0.0;
    // A zero or non-finite forward says nothing of how the cameras turn.
    auto direction = [](const Eigen::Vector3d& f) -> std::optional<Eigen::Vector3d> {
        const double length = f.norm();
        if (!std::isfinite(length) || length <= 0) return std::nullopt;
        return f / length;
    };
    std::vector<double> turns;
    std::vector<uint32_t> indices;
    std::vector<double> squared;
    for (uint32_t v : m_finite) {
        const auto forward = direction(m_poses[v].forward);
        if (!forward) continue;
        nearest(m_poses[v].centre, size_t(neighbours) + 1, indices, squared);
        double sum = 0;
        int count = 0;
        for (uint32_t n : indices) {
            if (n == v || count == neighbours) continue;
            const auto other = direction(m_poses[n].forward);
            if (!other) continue;
            sum += std::acos(std::clamp(forward->dot(*other), -1.0, 1.0));
            ++count;
        }
        if (count > 0) turns.push_back(sum / count);
    }
    if (turns.empty()) return 0.0;
    const auto mid = turns.begin() + std::ptrdiff_t(turns.size() / 2);
    std::nth_element(turns.begin(), mid, turns.end());
    return *mid;
}

}  // namespace tessera::ibr
