#include "tessera/ibr/LayerCount.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace tessera::ibr;
using Eigen::Vector3d;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Cameras along x, all looking down +z, each turned by `yawDegrees` about y from the last
// one alternately left and right (a walk whose axes wobble).
std::vector<ViewPose> walk(int n, double yawDegrees) {
    std::vector<ViewPose> views;
    for (int i = 0; i < n; ++i) {
        const double yaw = (i % 2 ? 0.5 : -0.5) * yawDegrees * kDegree;
        views.push_back({Vector3d(0.3 * i, 0, 0), Vector3d(std::sin(yaw), 0, std::cos(yaw))});
    }
    return views;
}

// Cameras on a circle of radius 10 around the origin, every one looking at it.
std::vector<ViewPose> ring(int n) {
    std::vector<ViewPose> views;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        const Vector3d centre(10 * std::cos(a), 0, 10 * std::sin(a));
        views.push_back({centre, (-centre).normalized()});
    }
    return views;
}

}  // namespace

TEST(LayerCount, ParallelAxesTurnByNothing) {
    const ViewIndex index(walk(12, 0.0));
    EXPECT_NEAR(index.medianNeighbourTurn(4), 0.0, 1e-9);
    EXPECT_EQ(defaultLayerCount(index), kLayersWhereAxesAreParallel);
}

TEST(LayerCount, TheTurnIsTheMeanAngleToTheNearestViews) {
    // Neighbours alternate between +-yaw/2, so every pair of different parity differs by the
    // full yaw and same-parity pairs by nothing. An inner view's 4 nearest others are its two
    // neighbours on each side: two of each parity, a mean of yaw / 2.
    const ViewIndex index(walk(40, 10.0));
    EXPECT_NEAR(index.medianNeighbourTurn(4) / kDegree, 5.0, 1e-6);
    EXPECT_NEAR(index.medianNeighbourTurn(2) / kDegree, 10.0, 1e-6);
    EXPECT_EQ(defaultLayerCount(index), kLayersWhereAxesAreParallel);  // 5 degrees: under 6
    EXPECT_EQ(defaultLayerCount(ViewIndex(walk(40, 14.0))), kLayersWhereCamerasTurn);  // 7
}

TEST(LayerCount, CamerasAroundAnObjectTurn) {
    // 24 views around a ring: neighbours 15 degrees apart, the 4 nearest at 15, 15, 30, 30.
    const ViewIndex index(ring(24));
    EXPECT_NEAR(index.medianNeighbourTurn(4) / kDegree, 22.5, 1e-6);
    EXPECT_NEAR(neighbourTurnDegrees(index), 22.5, 1e-6);
    EXPECT_EQ(defaultLayerCount(index), kLayersWhereCamerasTurn);
}

TEST(LayerCount, FewOrBrokenViewsFallBackToParallel) {
    EXPECT_EQ(ViewIndex().medianNeighbourTurn(4), 0.0);
    EXPECT_EQ(defaultLayerCount(ViewIndex()), kLayersWhereAxesAreParallel);
    EXPECT_EQ(defaultLayerCount(ViewIndex(ring(1))), kLayersWhereAxesAreParallel);
    // Two views turned 90 degrees: each one's only neighbour is the other.
    EXPECT_NEAR(ViewIndex(std::vector<ViewPose>{{Vector3d(0, 0, 0), Vector3d(0, 0, 1)},
                                                {Vector3d(1, 0, 0), Vector3d(1, 0, 0)}})
                        .medianNeighbourTurn(4) /
                    kDegree,
                90.0, 1e-9);
    // Non-finite centres are not in the index; zero or non-finite forwards are skipped.
    std::vector<ViewPose> hostile = walk(8, 0.0);
    hostile[2].centre.x() = NAN;
    hostile[3].forward = Vector3d::Zero();
    hostile[5].forward = Vector3d(INFINITY, 0, 0);
    const double turn = ViewIndex(hostile).medianNeighbourTurn(4);
    EXPECT_TRUE(std::isfinite(turn));
    EXPECT_NEAR(turn, 0.0, 1e-9);
}
