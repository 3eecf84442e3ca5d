#pragma once
// Which views are near each other in space: what the bake's selection scores a view
// against, and what densify picks its stereo neighbours from.

#include <Eigen/Core>

#include <span>
#include <vector>

namespace tessera::baker {

// The views each view is scored against: its K nearest others by camera centre (ties by
// index), sorted by index; k <= 0: all others when there are at most 31 views, else 30.
std::vector<std::vector<int>> nearestViews(std::span<const Eigen::Vector3d> centres, int k);

}  // namespace tessera::baker
