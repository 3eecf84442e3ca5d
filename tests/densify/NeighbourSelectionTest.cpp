// The neighbour choice compares each view with its nearest views only and loads their
// points on demand: on a long walk it must choose what comparing every pair chooses, load
// each view's points a bounded number of times, and pass a loader's error on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "densify/NeighbourSelection.h"

using namespace tessera;
using namespace tessera::densify;

namespace {

// `n` cameras 1 m apart along x, all looking down +z at a wall 10 m away; wall points 0.25 m
// apart, each seen by the views within 3 m of it (as along a street: far views see other
// parts of it).
struct Walk {
    std::vector<ibr::Camera> cameras;
    std::vector<ViewPoints> points;
};

Walk walk(int n) {
    Walk w;
    const ibr::Intrinsics k{500, 500, 320, 240, 640, 480};
    for (int i = 0; i < n; ++i)
        w.cameras.push_back(ibr::Camera(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-i, 0, 0)));
    w.points.resize(static_cast<size_t>(n));
    uint64_t id = 1;
    for (double x = -3; x <= n + 2; x += 0.25, ++id)
        for (int i = 0; i < n; ++i)
            if (std::abs(x - i) <= 3) {
                // Points off the wall's plane a little, so that the angles differ by point.
                w.points[static_cast<size_t>(i)].ids.push_back(id);
                w.points[static_cast<size_t>(i)].positions.push_back(
                    Eigen::Vector3d(x, std::fmod(x * 7.3, 2.0) - 1, 10 + std::fmod(x * 3.1, 1.0)));
            }
    return w;
}

}  // namespace

TEST(NeighbourSelection, NearestCandidatesChooseWhatEveryPairChooses) {
    const Walk w = walk(60);
    int loads = 0;
    const ViewPointsLoader load = [&](size_t v) -> Result<ViewPoints> {
        ++loads;
        return w.points[v];
    };
    NeighbourOptions all;
    all.candidates = 59;  // every other view
    NeighbourOptions near;
    near.candidates = 8;  // beyond 4 m nothing is shared
    const auto expected = selectNeighbours(w.cameras, load, all);
    ASSERT_TRUE(expected.ok()) << expected.error().message;
    loads = 0;
    const auto got = selectNeighbours(w.cameras, load, near);
    ASSERT_TRUE(got.ok()) << got.error().message;
    EXPECT_EQ(*got, *expected);
    for (size_t v = 0; v < w.cameras.size(); ++v) {
        ASSERT_EQ((*got)[v].size(), 4u) << "view " << v;
        for (size_t s : (*got)[v]) EXPECT_LE(std::abs(static_cast<double>(s) - static_cast<double>(v)), 4.0);
    }
    // Views visited along a space-filling curve, a few dozen views' points kept: each view is
    // read about once, not once per view that compares with it (9 times here).
    EXPECT_LE(loads, 2 * 60);
}

TEST(NeighbourSelection, AnglesOutsideTheRangeAreSkipped) {
    const Walk w = walk(12);
    const ViewPointsLoader load = [&](size_t v) -> Result<ViewPoints> { return w.points[v]; };
    NeighbourOptions o;
    o.count = 8;
    const auto wide = selectNeighbours(w.cameras, load, o);
    ASSERT_TRUE(wide.ok()) << wide.error().message;
    EXPECT_NE(std::find((*wide)[5].begin(), (*wide)[5].end(), 4u), (*wide)[5].end());
    o.minAngleDegrees = 8;  // 1 m apart at 10 m: about 5.7 degrees; 2 m: 11.4
    const auto got = selectNeighbours(w.cameras, load, o);
    ASSERT_TRUE(got.ok()) << got.error().message;
    for (size_t v = 0; v < w.cameras.size(); ++v) {
        EXPECT_FALSE((*got)[v].empty()) << "view " << v;
        for (size_t s : (*got)[v]) EXPECT_GE(std::abs(static_cast<double>(s) - static_cast<double>(v)), 2.0);
    }
}

TEST(NeighbourSelection, ALoaderErrorIsReturned) {
    const Walk w = walk(10);
    const ViewPointsLoader load = [&](size_t v) -> Result<ViewPoints> {
        if (v == 7) return makeError("view 7: observations unreadable");
        return w.points[v];
    };
    const auto got = selectNeighbours(w.cameras, load, NeighbourOptions{});
    ASSERT_FALSE(got.ok());
    EXPECT_NE(got.error().message.find("view 7"), std::string::npos);
}
