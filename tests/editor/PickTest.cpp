// Picking: the label-map lookup, display-to-image mapping, and the geometric pick in a
// novel view over fronto-parallel superpixels at known depths.
#include <gtest/gtest.h>

#include "tessera/editor/Pick.h"

namespace tessera::editor {
namespace {

ibr::Camera camera(double x) {
    ibr::Intrinsics k{100, 100, 20, 10, 40, 20};
    return ibr::Camera(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-x, 0, 0));
}

TEST(Pick, LabelMapAndDisplayMapping) {
    const format::LabelMap map{2, 2, {7, 8, 9, 10}};
    EXPECT_EQ(*superpixelAt(map, 1, 1), 10u);
    EXPECT_FALSE(superpixelAt(map, 2, 0).has_value());
    EXPECT_FALSE(superpixelAt(map, -1, 0).has_value());
    // A 40x20 image shown at twice its size at (100, 50).
    const auto p = imagePixelFromDisplay({100, 50}, {80, 40}, 40, 20, {141, 69});
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->x, 20);
    EXPECT_EQ(p->y, 9);
    EXPECT_FALSE(imagePixelFromDisplay({100, 50}, {80, 40}, 40, 20, {180, 60}).has_value());
    EXPECT_FALSE(imagePixelFromDisplay({100, 50}, {80, 40}, 40, 20, {99, 60}).has_value());
}

TEST(Pick, NovelPixelFindsTheNearestSuperpixelSurface) {
    // One 40x20 input view: superpixel 0 (left half) at depth 2, superpixel 1 (right half)
    // at depth 4.
    const ibr::Camera input = camera(0);
    format::LabelMap map{40, 20, std::vector<uint32_t>(800)};
    for (int y = 0; y < 20; ++y)
        for (int x = 20; x < 40; ++x) map.ids[size_t(y * 40 + x)] = 1;
    std::vector<format::SuperpixelRecord> sps(2);
    sps[0].fplanDepth = 2;
    sps[1].fplanDepth = 4;
    const std::vector<uint8_t> labels{0, 2};
    const PickView view{3, &input, &map, sps, labels};

    // At the input camera: the pixel's own superpixel.
    auto hit = pickNovelPixel(input, {10.5, 10.5}, std::span(&view, 1));
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->view, 3u);
    EXPECT_EQ(hit->superpixel, 0u);
    EXPECT_NEAR(hit->distance, 2 * std::sqrt(1 + std::pow(9.5 / 100, 2) + std::pow(0.5 / 100, 2)), 1e-9);
    hit = pickNovelPixel(input, {30.5, 10.5}, std::span(&view, 1));
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->superpixel, 1u);

    // A camera 0.2 to the right, looking at pixel 21.5 (just right of the input's split):
    // the ray meets depth 2 at x = 0.2 + 2 * 0.015 = 0.23, which the input sees at pixel
    // 20 + 100 * 0.23 / 2 = 31.5: superpixel 1's pixels, so not superpixel 0's plane; it meets depth 4 at
    // x = 0.26, pixel 26.5: superpixel 1.
    const ibr::Camera moved = camera(0.2);
    hit = pickNovelPixel(moved, {21.5, 10.5}, std::span(&view, 1));
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->superpixel, 1u);
    // Pixel 5.5: depth 2 at x = 0.2 - 0.29 = -0.09 -> input pixel 15.5, superpixel 0 (nearest).
    hit = pickNovelPixel(moved, {5.5, 10.5}, std::span(&view, 1));
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->superpixel, 0u);
    // A ray leaving the input's field of view hits nothing.
    EXPECT_FALSE(pickNovelPixel(camera(10), {20, 10}, std::span(&view, 1)).has_value());
}

}  // namespace
}  // namespace tessera::editor
