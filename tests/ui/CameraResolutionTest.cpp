// The glue tessera-view's window and tessera-edit's novel view share around
// DynamicResolution: the camera-moved signal, the controller driven by it, the render size
// and the panels' line.
#include "tessera/ui/CameraResolution.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using tessera::ibr::Camera;
using tessera::ibr::Intrinsics;
using tessera::ui::CameraResolution;
using tessera::ui::RenderSize;

namespace {

Camera cameraAt(const Eigen::Vector3d& centre, double yawRadians = 0, int width = 640, int height = 360) {
    const Intrinsics k{500.0 * width / 640, 500.0 * width / 640, width / 2.0, height / 2.0, width, height};
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yawRadians, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return Camera(k, r, -r * centre);
}

// Frames of a renderer whose time is proportional to its pixels: `fullMs` at full size.
// Returns how many times beginFrame reported a new scale.
int frames(CameraResolution& r, int count, bool moving, double fullMs, Eigen::Vector3d& position) {
    int changes = 0;
    for (int i = 0; i < count; ++i) {
        if (moving) position.x() += 0.01;
        const double ms = fullMs * r.scale() * r.scale();
        if (r.beginFrame(cameraAt(position), ms)) ++changes;
    }
    return changes;
}

}  // namespace

TEST(CameraResolution, CameraMovedSeesPoseSizeAndFocalLength) {
    const Camera a = cameraAt({1, 2, 3});
    EXPECT_FALSE(tessera::ui::cameraMoved(a, a));
    EXPECT_FALSE(tessera::ui::cameraMoved(a, cameraAt({1, 2, 3 + 1e-13}))) << "rounding is not motion";
    EXPECT_FALSE(tessera::ui::cameraMoved(cameraAt({0, 0, 0}), cameraAt({0, 0, 1e-14}))) << "nor near the origin";
    EXPECT_TRUE(tessera::ui::cameraMoved(a, cameraAt({1, 2, 3.001})));
    EXPECT_TRUE(tessera::ui::cameraMoved(a, cameraAt({1, 2, 3}, 0.001)));
    EXPECT_TRUE(tessera::ui::cameraMoved(a, cameraAt({1, 2, 3}, 0, 800, 360)));
    EXPECT_TRUE(tessera::ui::cameraMoved(a, cameraAt({1, 2, 3}, 0, 640, 400)));
    Intrinsics zoomed = a.intrinsics();
    zoomed.fx *= 1.1;
    zoomed.fy *= 1.1;
    EXPECT_TRUE(tessera::ui::cameraMoved(a, Camera(zoomed, a.rotation(), a.translation())));
}

TEST(CameraResolution, MovingScalesDownStillRefinesToFullSize) {
    CameraResolution r(30, true);
    EXPECT_DOUBLE_EQ(r.targetFps(), 30);
    EXPECT_DOUBLE_EQ(r.scale(), 1.0);
    Eigen::Vector3d position(0, 0, 0);
    // The first frame has nothing measured: no change whatever it is given.
    EXPECT_FALSE(r.beginFrame(cameraAt(position), -1));
    // 100 ms at full size, moving: the largest scale that holds 33 ms is 0.5 (25 ms).
    const int down = frames(r, 200, true, 100, position);
    EXPECT_DOUBLE_EQ(r.scale(), 0.5);
    EXPECT_EQ(down, 4) << "1 -> 0.875 -> 0.75 -> 0.625 -> 0.5, each step reported once";
    EXPECT_FALSE(r.refining());
    EXPECT_EQ(r.renderSize(640, 360), (RenderSize{320, 180}));
    EXPECT_NE(r.describe(640, 360).find("50% of 640x360"), std::string::npos) << r.describe(640, 360);
    // The same camera frame after frame: refining, back to full size, one step at a time.
    const int up = frames(r, 60, false, 100, position);
    EXPECT_TRUE(r.refining());
    EXPECT_DOUBLE_EQ(r.scale(), 1.0);
    EXPECT_EQ(up, 4);
    EXPECT_EQ(r.renderSize(640, 360), (RenderSize{640, 360}));
    EXPECT_NE(r.describe(640, 360).find("camera still: refining"), std::string::npos) << r.describe(640, 360);
    // Moving again: down again.
    frames(r, 100, true, 100, position);
    EXPECT_DOUBLE_EQ(r.scale(), 0.5);
}

TEST(CameraResolution, ResizingTheViewCountsAsMotion) {
    CameraResolution r(30, true);
    Eigen::Vector3d position(0, 0, 0);
    frames(r, 100, true, 100, position);
    ASSERT_DOUBLE_EQ(r.scale(), 0.5);
    // Still, but a new size every frame (a window being resized): no refining.
    for (int i = 0; i < 60; ++i) r.beginFrame(cameraAt(position, 0, 640 + 2 * i, 360), 25);
    EXPECT_FALSE(r.refining());
    EXPECT_LT(r.scale(), 1.0);
}

TEST(CameraResolution, DisabledIsAlwaysFullSize) {
    CameraResolution r(1000, false);  // a target no frame meets
    Eigen::Vector3d position(0, 0, 0);
    EXPECT_EQ(frames(r, 200, true, 100, position), 0);
    EXPECT_FALSE(r.enabled());
    EXPECT_DOUBLE_EQ(r.scale(), 1.0);
    EXPECT_EQ(r.renderSize(654, 332), (RenderSize{654, 332}));
}

TEST(CameraResolution, PanelLine) {
    using tessera::ui::resolutionText;
    EXPECT_EQ(resolutionText(true, 0.5, false, 30, 640, 360), "resolution 50% (640x360), holding 30 FPS");
    EXPECT_EQ(resolutionText(true, 0.875, true, 30, 1120, 630),
              "resolution 88% (1120x630), still: refining; target 30 FPS");
    EXPECT_EQ(resolutionText(false, 0.5, false, 30, 1280, 720), "resolution 100% (1280x720)");
}
