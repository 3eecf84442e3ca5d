#pragma once
// An order of views in which neighbours in space stay near each other: the camera centres
// along a Morton (Z-order) curve. The bake cuts it into shards, so that a shard's views and
// the neighbours their selection needs overlap as much as possible. Deterministic from the
// centres alone (ties by index), so that every task of a sharded job computes the same order.

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <vector>

namespace tessera::baker {

// View indices in curve order.
std::vector<size_t> spatialOrder(std::span<const Eigen::Vector3d> centres);

// `count` contiguous blocks of that order of near-equal size (sizes differ by at most one),
// each sorted by view index. count must be in [1, centres.size()].
std::vector<std::vector<size_t>> spatialPartition(std::span<const Eigen::Vector3d> centres,
                                                  size_t count);

}  // namespace tessera::baker
