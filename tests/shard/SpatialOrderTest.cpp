// The spatial order and partition the shards are cut from.
#include <gtest/gtest.h>

#include <algorithm>

#include "shard/SpatialOrder.h"

using tessera::baker::spatialOrder;
using tessera::baker::spatialPartition;

TEST(SpatialOrder, ALineIsOrderedAlongItWhateverTheIndexOrder) {
    // Cameras along x, listed out of order: the curve visits them by position.
    std::vector<Eigen::Vector3d> centres;
    for (int i : {5, 2, 7, 0, 3, 6, 1, 4}) centres.emplace_back(i * 0.5, 0.1, 0.0);
    const auto order = spatialOrder(centres);
    std::vector<double> xs;
    for (size_t v : order) xs.push_back(centres[v].x());
    EXPECT_TRUE(std::is_sorted(xs.begin(), xs.end()));
}

TEST(SpatialOrder, PartitionCoversEveryViewOnceInNearEqualContiguousBlocks) {
    std::vector<Eigen::Vector3d> centres;
    for (int i = 0; i < 23; ++i) centres.emplace_back(i * 1.0, (i % 3) * 0.2, 0.0);
    for (size_t count : {1u, 2u, 5u, 23u}) {
        const auto blocks = spatialPartition(centres, count);
        ASSERT_EQ(blocks.size(), count);
        std::vector<size_t> all;
        for (const auto& b : blocks) {
            EXPECT_GE(b.size(), 23 / count);
            EXPECT_LE(b.size(), 23 / count + 1);
            EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
            all.insert(all.end(), b.begin(), b.end());
        }
        std::sort(all.begin(), all.end());
        for (size_t v = 0; v < all.size(); ++v) EXPECT_EQ(all[v], v);
    }
    // Along the street: each block is one stretch of it (ids here are positions).
    const auto five = spatialPartition(centres, 5);
    for (const auto& b : five) EXPECT_EQ(b.back() - b.front() + 1, b.size());
}

TEST(SpatialOrder, IdenticalCentresKeepIndexOrder) {
    std::vector<Eigen::Vector3d> centres(4, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(spatialOrder(centres), (std::vector<size_t>{0, 1, 2, 3}));
}
