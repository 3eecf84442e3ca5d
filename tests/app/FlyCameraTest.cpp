// Free navigation: WASD moves in the camera's frame at the wheel-scaled speed, the mouse
// turns without rolling, reset and jumps restore poses exactly.
#include <gtest/gtest.h>

#include "tessera/shell/FlyCamera.h"

namespace tessera::shell {
namespace {

ibr::CameraKeyframe home() {
    ibr::CameraKeyframe k;
    k.position = {1, 2, 3};
    k.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
    k.fovYDegrees = 50;
    return k;
}

TEST(FlyCamera, ForwardMovesAlongTheViewDirectionAtTheSpeed) {
    FlyCamera fly(home(), 2.0);
    const ibr::Camera before = fly.camera(64, 48);
    FlyInput in;
    in.forward = 1;
    fly.update(in, 0.5);
    const ibr::Camera after = fly.camera(64, 48);
    EXPECT_LT((after.centre() - (before.centre() + before.forward() * 1.0)).norm(), 1e-12);
    in = {};
    in.right = 1;
    fly.update(in, 0.5);
    // Right is the camera's +x axis.
    const Eigen::Vector3d right = before.rotation().row(0).transpose();
    EXPECT_LT((fly.camera(64, 48).centre() - (after.centre() + right)).norm(), 1e-12);
}

TEST(FlyCamera, WheelScalesTheSpeed) {
    FlyCamera fly(home(), 1.0);
    FlyInput in;
    in.wheel = 2;
    fly.update(in, 0);
    EXPECT_NEAR(fly.speed(), 1.44, 1e-12);
    in.wheel = -2;
    fly.update(in, 0);
    EXPECT_NEAR(fly.speed(), 1.0, 1e-12);
}

TEST(FlyCamera, MouseTurnsRightAndUpWithoutRoll) {
    FlyCamera fly(home(), 1.0);
    const ibr::Camera before = fly.camera(64, 48);
    FlyInput in;
    in.yawPixels = 100;    // mouse to the right
    in.pitchPixels = -50;  // mouse up
    fly.update(in, 0);
    const ibr::Camera after = fly.camera(64, 48);
    // The new view direction, in the old camera's frame: to the right (+x) and up (-y).
    const Eigen::Vector3d d = before.rotation() * after.forward();
    EXPECT_GT(d.x(), 0.1);
    EXPECT_LT(d.y(), -0.05);
    // No roll: the new right axis stays perpendicular to the home camera's up axis.
    const Eigen::Vector3d homeUp = before.rotation().row(1).transpose();
    EXPECT_NEAR(after.rotation().row(0).dot(homeUp), 0.0, 1e-12);
}

TEST(FlyCamera, ResetAndJumpRestorePoses) {
    FlyCamera fly(home(), 1.0);
    FlyInput in;
    in.forward = 1;
    in.yawPixels = 40;
    fly.update(in, 1.0);
    fly.reset();
    EXPECT_EQ(fly.pose().position, home().position);
    EXPECT_LT(fly.pose().orientation.angularDistance(home().orientation), 1e-12);
    ibr::CameraKeyframe other = home();
    other.position = {-5, 0, 0};
    other.fovYDegrees = 70;
    fly.jumpTo(other);
    EXPECT_EQ(fly.pose().position, other.position);
    EXPECT_EQ(fly.pose().fovYDegrees, 70);
}

}  // namespace
}  // namespace tessera::shell
