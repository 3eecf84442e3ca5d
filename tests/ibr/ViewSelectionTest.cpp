#include "TestCameras.h"
#include "tessera/ibr/ViewSelection.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tessera::ibr;
using Eigen::Vector3d;

namespace {

// Cameras on a line x = 0..7 at z = 0, all looking towards +z.
std::vector<ViewPose> rig() {
    std::vector<ViewPose> v;
    for (int i = 0; i < 8; ++i) v.push_back({Vector3d(i, 0, 0), Vector3d::UnitZ()});
    return v;
}

}  // namespace

TEST(ViewSelection, PicksTheNearestViews) {
    const auto views = rig();
    const ViewPose novel{Vector3d(3.4, 0.1, 0.2), Vector3d::UnitZ()};
    const auto chosen = selectViews(novel, views);
    EXPECT_EQ(chosen, (std::vector<int>{3, 4, 2, 5}));
    ViewSelectionOptions two;
    two.count = 2;
    EXPECT_EQ(selectViews(novel, views, two), (std::vector<int>{3, 4}));
    EXPECT_DOUBLE_EQ(medianCameraSpacing(views), 1.0);
}

TEST(ViewSelection, AngleTermAndFacingAway) {
    auto views = rig();
    // View 3 is nearest but turned 60 degrees: with a strong angle weight it loses.
    views[3].forward = Vector3d(std::sin(1.047), 0, std::cos(1.047));
    // View 4 faces away: never chosen, even though it is near.
    views[4].forward = -Vector3d::UnitZ();
    const ViewPose novel{Vector3d(3.5, 0, 0), Vector3d::UnitZ()};
    const auto plain = selectViews(novel, views);
    EXPECT_EQ(std::count(plain.begin(), plain.end(), 4), 0);
    ViewSelectionOptions strong;
    strong.angleWeight = 5;
    const auto chosen = selectViews(novel, views, strong);
    EXPECT_EQ(chosen, (std::vector<int>{2, 5, 1, 6}));
    EXPECT_TRUE(std::isinf(viewScore(novel, views[4], strong)));
    // A camera built from a real pose agrees with its ViewPose.
    const Camera cam = test::lookAt(Vector3d(1, 2, 3), Vector3d(1, 2, 10));
    EXPECT_LT((ViewPose::of(cam).forward - Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_LT((ViewPose::of(cam).centre - Vector3d(1, 2, 3)).norm(), 1e-12);
}

TEST(ViewSelection, DeterministicTiesAndBadPoses) {
    auto views = rig();
    const ViewPose novel{Vector3d(3.5, 0, 0), Vector3d::UnitZ()};
    ViewSelectionOptions one;
    one.count = 1;
    EXPECT_EQ(selectViews(novel, views, one), std::vector<int>{3});  // 3 and 4 tie: lower index
    views[3].centre = Vector3d(NAN, 0, 0);
    views[2].forward = Vector3d::Zero();
    const auto chosen = selectViews(novel, views);
    EXPECT_EQ(chosen, (std::vector<int>{4, 5, 1, 6}));
    EXPECT_TRUE(selectViews(novel, {}).empty());
}
