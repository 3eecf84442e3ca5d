// A view's coarse depth in its own camera (tessera/frame/ViewDepthImage.h): per block the nearest
// depth of its superpixels, each at its plane or fronto-parallel depth, -1 where none has one.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/frame/ViewData.h"
#include "tessera/frame/ViewDepthImage.h"

namespace tessera::frame {
namespace {

// A quad of four world points at the given pixels and depths of `camera`.
std::array<std::array<float, 3>, 4> quadAt(const ibr::Camera& camera,
                                           const std::array<std::array<double, 3>, 4>& pixelDepth) {
    std::array<std::array<float, 3>, 4> quad{};
    for (size_t k = 0; k < 4; ++k) {
        const Eigen::Vector3d w =
            camera.unproject({pixelDepth[k][0], pixelDepth[k][1]}, pixelDepth[k][2]);
        quad[k] = {float(w.x()), float(w.y()), float(w.z())};
    }
    return quad;
}

TEST(ViewDepthImage, NearestPlaneOrFrontoParallelDepthPerBlock) {
    ibr::Intrinsics k;
    k.width = 16;
    k.height = 8;
    k.fx = k.fy = 20;
    k.cx = 8;
    k.cy = 4;
    // A camera off the origin, turned: the depths are its own.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const ibr::Camera camera(k, r, Eigen::Vector3d(0.5, -0.2, 1.0));
    // Superpixel 0: columns 0-7, fronto-parallel at depth 5. Superpixel 1: columns 8-15, a
    // plane whose inverse depth falls linearly from 1/8 at u = 8 to 1/12 at u = 16 (PLAN);
    // its fronto-parallel quad (at 100) must not be used. Superpixel 2: no depth, the bottom
    // right block.
    std::vector<SuperpixelDraw> draws(3);
    draws[0].hasDepth = true;
    draws[0].fplanQuad = quadAt(camera, {{{0, 0, 5}, {8, 0, 5}, {8, 8, 5}, {0, 8, 5}}});
    draws[1].hasDepth = draws[1].hasPlane = true;
    draws[1].fplanQuad = quadAt(camera, {{{8, 0, 100}, {16, 0, 100}, {16, 8, 100}, {8, 8, 100}}});
    draws[1].planQuad = quadAt(camera, {{{8, 0, 8}, {16, 0, 12}, {16, 8, 12}, {8, 8, 8}}});
    std::vector<uint32_t> ids(16 * 8);
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 16; ++x) ids[y * 16 + x] = x < 8 ? 0 : (x >= 12 && y >= 4 ? 2 : 1);
    // Superpixel 0 reaches into the block of columns 8-11, rows 0-3 at one pixel.
    ids[0 * 16 + 8] = 0;

    const ViewDepthImage image = viewDepthImage(camera, 16, 8, ids, draws);
    ASSERT_EQ(image.width, 4u);
    ASSERT_EQ(image.height, 2u);
    ASSERT_EQ(image.nearest.size(), 8u);
    // Fronto-parallel blocks.
    EXPECT_NEAR(image.nearest[0], 5.0f, 1e-4f);
    EXPECT_NEAR(image.nearest[5], 5.0f, 1e-4f);
    // The plane's nearest pixel centre in the block of columns 8-11, rows 4-7: u = 8.5, where
    // 1/z = 1/8 - (1/8 - 1/12) * 0.5 / 8.
    const double inv = 1.0 / 8 - (1.0 / 8 - 1.0 / 12) * 0.5 / 8;
    EXPECT_NEAR(image.nearest[4 + 2], float(1.0 / inv), 1e-3f);
    // The block superpixel 0 reaches into: its depth, the nearer.
    EXPECT_NEAR(image.nearest[2], 5.0f, 1e-4f);
    // Columns 12-15, rows 0-3: the plane from u = 12.5.
    const double inv12 = 1.0 / 8 - (1.0 / 8 - 1.0 / 12) * 4.5 / 8;
    EXPECT_NEAR(image.nearest[3], float(1.0 / inv12), 1e-3f);
    // No depth in the block: -1.
    EXPECT_EQ(image.nearest[4 + 3], -1.0f);
}

TEST(ViewDepthImage, SafeOnMissingOrForeignLabels) {
    ibr::Intrinsics k;
    k.width = 5;
    k.height = 3;
    k.fx = k.fy = 10;
    const ibr::Camera camera(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    // Ids past the superpixels and a label map of the wrong size draw nothing.
    const std::vector<SuperpixelDraw> none;
    const std::vector<uint32_t> ids(15, 7);
    const ViewDepthImage image = viewDepthImage(camera, 5, 3, ids, none);
    EXPECT_EQ(image.width, 2u);
    EXPECT_EQ(image.height, 1u);
    for (float d : image.nearest) EXPECT_EQ(d, -1.0f);
    const ViewDepthImage wrong = viewDepthImage(camera, 5, 3, std::vector<uint32_t>(3, 0), none);
    for (float d : wrong.nearest) EXPECT_EQ(d, -1.0f);
    // A quad behind the camera has no depth in it.
    std::vector<SuperpixelDraw> behind(1);
    behind[0].hasDepth = true;
    behind[0].fplanQuad = {{{0, 0, -2}, {1, 0, -2}, {1, 1, -2}, {0, 1, -2}}};
    const ViewDepthImage back = viewDepthImage(camera, 5, 3, std::vector<uint32_t>(15, 0), behind);
    for (float d : back.nearest) EXPECT_EQ(d, -1.0f);
}

}  // namespace
}  // namespace tessera::frame
