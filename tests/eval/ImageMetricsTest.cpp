// PSNR and SSIM on images whose answer is known or ordered: identical images, a constant
// offset (exact MSE), symmetry, more distortion scoring lower, size mismatches; and the
// error heat map's scale.
#include <gtest/gtest.h>

#include <cmath>

#include "TestImages.h"
#include "tessera/eval/ImageMetrics.h"

namespace tessera::eval::test {
namespace {

TEST(ImageMetrics, IdenticalImages) {
    const Image a = texturedImage(40, 30, 1);
    EXPECT_TRUE(std::isinf(*psnr(a, a)));
    EXPECT_NEAR(*ssim(a, a), 1.0, 1e-12);
}

TEST(ImageMetrics, PsnrOfAKnownOffset) {
    // Red +9 everywhere (no clipping: red stays under 247), green and blue equal: MSE = 81 / 3.
    Image a(16, 8, Rgba{100, 50, 200, 255});
    Image b(16, 8, Rgba{109, 50, 200, 255});
    EXPECT_NEAR(*psnr(a, b), 10 * std::log10(255.0 * 255.0 / 27.0), 1e-9);
    // Alpha is not part of the image's colour.
    Image c(16, 8, Rgba{109, 50, 200, 0});
    EXPECT_NEAR(*psnr(a, c), *psnr(a, b), 1e-12);
}

TEST(ImageMetrics, SsimOfFlatImagesFollowsTheLuminanceTerm) {
    // Flat images: sigma terms vanish, SSIM = (2 m1 m2 + C1) / (m1^2 + m2^2 + C1) per channel.
    Image a(20, 20, Rgba{100, 100, 100, 255});
    Image b(20, 20, Rgba{120, 100, 100, 255});
    const double c1 = 2.55 * 2.55;
    const double red = (2 * 100.0 * 120 + c1) / (100.0 * 100 + 120.0 * 120 + c1);
    EXPECT_NEAR(*ssim(a, b), (red + 2.0) / 3.0, 1e-9);
}

TEST(ImageMetrics, SymmetricAndOrderedByDistortion) {
    const Image a = texturedImage(64, 48, 2);
    const Image mild = addNoise(a, 8, 3), strong = addNoise(a, 40, 4), blurred = boxBlur(a);
    EXPECT_NEAR(*ssim(a, mild), *ssim(mild, a), 1e-12);
    EXPECT_NEAR(*psnr(a, mild), *psnr(mild, a), 1e-12);
    EXPECT_GT(*psnr(a, mild), *psnr(a, strong));
    EXPECT_GT(*ssim(a, mild), *ssim(a, strong));
    EXPECT_LT(*ssim(a, blurred), 0.99);
    EXPECT_GT(*ssim(a, strong), -1.0);
    EXPECT_LT(*ssim(a, strong), 0.9);
}

TEST(ImageMetrics, TinyImagesReflectTheWindowRepeatedly) {
    // Narrower than the 11-pixel window: the border is reflected more than once, and the
    // result is still a proper similarity.
    const Image a = texturedImage(3, 2, 5), b = addNoise(a, 30, 6);
    const double s = *ssim(a, b);
    EXPECT_TRUE(std::isfinite(s));
    EXPECT_LT(s, 1.0);
    EXPECT_NEAR(*ssim(a, a), 1.0, 1e-12);
    const Image one(1, 1, Rgba{10, 20, 30, 255});
    EXPECT_NEAR(*ssim(one, one), 1.0, 1e-12);
}

TEST(ImageMetrics, SizeMismatchIsAnError) {
    const Image a(10, 10), b(10, 11);
    auto p = psnr(a, b);
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.error().message.find("10x10 and 10x11"), std::string::npos) << p.error().message;
    EXPECT_FALSE(ssim(a, b).ok());
    EXPECT_FALSE(errorHeatMap(a, b).ok());
    EXPECT_FALSE(psnr(Image(), Image()).ok());
}

TEST(ImageMetrics, HeatMapScale) {
    Image a(4, 1, Rgba{0, 0, 0, 255});
    Image b = a;
    b.at(1, 0)[0] = b.at(1, 0)[1] = b.at(1, 0)[2] = 32;   // half the scale
    b.at(2, 0)[0] = b.at(2, 0)[1] = b.at(2, 0)[2] = 64;   // the top of the scale
    b.at(3, 0)[0] = b.at(3, 0)[1] = b.at(3, 0)[2] = 200;  // above: clamped to white
    const Image heat = *errorHeatMap(a, b);
    const uint8_t* zero = heat.at(0, 0);
    EXPECT_EQ(zero[0] + zero[1] + zero[2], 0);
    const Rgba mid = heatColour(0.5);
    EXPECT_EQ(heat.at(1, 0)[0], mid.r);
    EXPECT_EQ(heat.at(1, 0)[2], mid.b);
    for (int x : {2, 3})
        for (int c = 0; c < 3; ++c) EXPECT_EQ(heat.at(x, 0)[c], 255) << x;
    // Brighter for larger errors.
    auto brightness = [](Rgba c) { return c.r + c.g + c.b; };
    for (double t = 0.1; t <= 1.0; t += 0.1)
        EXPECT_GT(brightness(heatColour(t)), brightness(heatColour(t - 0.1)));
}

TEST(ImageResize, BilinearMapsPixelCentresAndClampsEdges) {
    Image two(2, 1);
    two.at(0, 0)[0] = 0;
    two.at(1, 0)[0] = 100;
    const Image four = resizeBilinear(two, 4, 1);
    ASSERT_EQ(four.width, 4);
    // Output centres 0.5, 1.5, 2.5, 3.5 land on source -0.25 (clamped), 0.25, 0.75, 1.25 (clamped).
    EXPECT_EQ(four.at(0, 0)[0], 0);
    EXPECT_EQ(four.at(1, 0)[0], 25);
    EXPECT_EQ(four.at(2, 0)[0], 75);
    EXPECT_EQ(four.at(3, 0)[0], 100);
    EXPECT_EQ(four.at(2, 0)[3], 255);  // alpha filtered like colour
    const Image flat(5, 3, Rgba{10, 20, 30, 40});
    const Image up = resizeBilinear(flat, 13, 8);
    for (int y = 0; y < up.height; ++y)
        for (int x = 0; x < up.width; ++x) EXPECT_EQ(up.at(x, y)[2], 30);
    EXPECT_EQ(resizeBilinear(flat, 5, 3).pixels, flat.pixels);  // same size: a copy
    EXPECT_TRUE(resizeBilinear(Image(), 4, 4).empty());
}

}  // namespace
}  // namespace tessera::eval::test
