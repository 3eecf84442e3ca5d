#pragma once
// ViewIndex: selectViews and medianCameraSpacing for captures of thousands of views, by a
// k-d tree over the camera centres (nanoflann) instead of a scan of every view. The answers
// are exactly those of the scans in ViewSelection.h, ties included: a view's score is at
// least its distance over distanceScale, so once the k-th best score found is below the
// distance of the nearest view not yet looked at, no other view can enter.

#include "tessera/ibr/ViewSelection.h"

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace tessera::ibr {

class ViewIndex {
public:
    ViewIndex();
    // Builds the tree over `views` (copied). Views with non-finite centres are left out:
    // selectViews never chooses them either.
    explicit ViewIndex(std::span<const ViewPose> views);
    ViewIndex(ViewIndex&&) noexcept;
    ViewIndex& operator=(ViewIndex&&) noexcept;
    ~ViewIndex();

    size_t size() const { return m_poses.size(); }
    const ViewPose& pose(int view) const { return m_poses[size_t(view)]; }

    // selectViews(novel, views, options) restricted to the views where `usable(view)` is
    // true (all when it is empty). Cost: O(log n) per view looked at, and it looks at the
    // nearest ones first, so a few dozen for a walkthrough, however many views there are.
    std::vector<int> select(const ViewPose& novel, const ViewSelectionOptions& options,
                            const std::function<bool(int)>& usable = {}) const;

    // medianCameraSpacing(views), in O(n log n).
    double medianSpacing() const;

    // How much a capture's cameras turn between neighbours: per view, the mean angle in
    // radians between its forward and those of its `neighbours` nearest other views (by
    // centre), and the median of that over the views; 0 with fewer than two views. Near 0
    // for a walk or a drive (the axes parallel), tens of degrees for photos taken around an
    // object or from inside a courtyard. O(n log n).
    double medianNeighbourTurn(int neighbours = 4) const;

private:
    struct Tree;
    // Indices of the `count` views nearest `point` (fewer when the tree holds fewer), nearest
    // first, and their distances.
    void nearest(const Eigen::Vector3d& point, size_t count, std::vector<uint32_t>& indices,
                 std::vector<double>& squaredDistances) const;

    std::vector<ViewPose> m_poses;
    std::vector<uint32_t> m_finite;  // the views in the tree (tree index -> view index)
    std::unique_ptr<Tree> m_tree;
};

}  // namespace tessera::ibr
