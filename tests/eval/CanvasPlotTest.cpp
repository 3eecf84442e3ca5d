// The CPU raster and the plots drawn with it: text lands where its measured box says, lines
// and dots in their colour, a higher value is drawn higher, ticks are round and cover the
// data, shrinking averages pixels.
#include <gtest/gtest.h>

#include <cmath>

#include "tessera/eval/Canvas.h"
#include "tessera/eval/Plot.h"

namespace tessera::eval {
namespace {

bool isColour(const Image& img, int x, int y, Rgba c) {
    const uint8_t* p = img.at(x, y);
    return p[0] == c.r && p[1] == c.g && p[2] == c.b;
}

// Mean row of the pixels of colour c in rows [y0, y1), -1 when there are none.
double meanRowOf(const Image& img, Rgba c, int y0, int y1, int x0 = 0, int x1 = -1) {
    if (x1 < 0) x1 = img.width;
    double sum = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (isColour(img, x, y, c)) {
                sum += y;
                ++n;
            }
    return n ? sum / n : -1;
}

TEST(Canvas, TextStaysInItsMeasuredBox) {
    constexpr Rgba kInk{0, 0, 0, 255};
    Canvas c(200, 60);
    const int scale = 2, x = 20, y = 10;
    c.text(x, y, "PSNR 24.5 dB", kInk, scale);
    const int w = Canvas::textWidth("PSNR 24.5 dB", scale), h = Canvas::textHeight(scale);
    int inside = 0, outside = 0;
    for (int py = 0; py < c.height(); ++py)
        for (int px = 0; px < c.width(); ++px)
            if (isColour(c.image(), px, py, kInk)) {
                const bool in = px >= x && px < x + w && py >= y && py < y + h;
                (in ? inside : outside)++;
            }
    EXPECT_GT(inside, 100);
    EXPECT_EQ(outside, 0);
    EXPECT_GT(Canvas::textWidth("selective", 1), Canvas::textWidth("plan", 1));

    Canvas other(200, 60);
    other.text(x, y, "PSNR 24.6 dB", kInk, scale);
    EXPECT_NE(c.image().pixels, other.image().pixels) << "different text drew the same pixels";
}

TEST(Canvas, ShapesClipAndPaste) {
    Canvas c(50, 40);
    c.fillRect(-10, -10, 20, 15, {255, 0, 0, 255});  // clipped at the corner
    EXPECT_TRUE(isColour(c.image(), 0, 0, {255, 0, 0, 255}));
    EXPECT_TRUE(isColour(c.image(), 9, 4, {255, 0, 0, 255}));
    EXPECT_FALSE(isColour(c.image(), 10, 4, {255, 0, 0, 255}));
    c.line(0, 39, 49, 20, {0, 0, 255, 255}, 3);
    EXPECT_TRUE(isColour(c.image(), 0, 39, {0, 0, 255, 255}));
    EXPECT_TRUE(isColour(c.image(), 49, 20, {0, 0, 255, 255}));
    Image patch(3, 2, Rgba{1, 2, 3, 255});
    c.paste(patch, 48, 38);  // partly outside
    EXPECT_TRUE(isColour(c.image(), 49, 39, {1, 2, 3, 255}));
}

TEST(Canvas, ShrinkAveragesWholeBlocks) {
    Image img(100, 10, Rgba{0, 0, 0, 255});
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 100; x += 2) img.at(x, y)[0] = 200;  // every other column
    const Image small = shrinkToWidth(img, 50);
    EXPECT_EQ(small.width, 50);
    EXPECT_EQ(small.height, 5);
    EXPECT_EQ(small.at(3, 2)[0], 100);
    EXPECT_EQ(shrinkToWidth(img, 200).width, 100);
    EXPECT_EQ(shrinkToWidth(img, 40).width, 33);  // factor 3
}

TEST(Plot, NiceTicksAreRoundAndCoverTheRange) {
    const std::vector<double> t = niceTicks(0.3, 9.7, 5);
    ASSERT_GE(t.size(), 2u);
    EXPECT_LE(t.front(), 0.3);
    EXPECT_GE(t.back(), 9.7);
    EXPECT_DOUBLE_EQ(t[1] - t[0], 2.0);
    const std::vector<double> small = niceTicks(20.12, 20.34, 6);
    EXPECT_NEAR(small[1] - small[0], 0.05, 1e-12);
    EXPECT_LE(small.front(), 20.12);
    EXPECT_GE(small.back(), 20.34);
}

TEST(Plot, LinePlotDrawsHigherValuesHigher) {
    LinePlot p;
    p.title = "PSNR per held-out view";
    p.yLabel = "PSNR (dB)";
    p.categories = {"test_000", "test_001", "test_002"};
    const Rgba high{200, 0, 0, 255}, low{0, 0, 200, 255};
    p.series = {{"high", high, {30, 31, 30}}, {"low", low, {20, 21, NAN}}};
    const Image img = renderLinePlot(p);
    ASSERT_EQ(img.width, p.width);
    ASSERT_EQ(img.height, p.height);
    const int plotBottom = img.height - 70;  // above the legend
    const double yHigh = meanRowOf(img, high, 0, plotBottom),
                 yLow = meanRowOf(img, low, 0, plotBottom);
    ASSERT_GT(yHigh, 0);
    ASSERT_GT(yLow, 0);
    EXPECT_LT(yHigh, yLow);
    // The legend shows both colours below the plot.
    EXPECT_GT(meanRowOf(img, high, plotBottom, img.height), 0);
    EXPECT_GT(meanRowOf(img, low, plotBottom, img.height), 0);
    // The NaN's slot (third category, right third) has no low-series colour.
    EXPECT_LT(meanRowOf(img, low, 0, plotBottom, img.width * 5 / 6, img.width), 0);
}

TEST(Plot, BoxPlotPlacesEachDistribution) {
    const Rgba slow{200, 0, 0, 255}, fast{0, 0, 200, 255};
    const BoxPlot p{
        "frame time per mode",
        "frame ms",
        {{"slow", slow, {50, 52, 51, 53, 49, 80}}, {"fast", fast, {10, 11, 12, 9, 10, 10}}}};
    const Image img = renderBoxPlot(p);
    const int bottom = img.height - 70;
    const double ySlow = meanRowOf(img, slow, 0, bottom, 0, img.width / 2 + 20);
    const double yFast = meanRowOf(img, fast, 0, bottom, img.width / 2 + 20, img.width);
    ASSERT_GT(ySlow, 0);
    ASSERT_GT(yFast, 0);
    EXPECT_LT(ySlow, yFast);
}

}  // namespace
}  // namespace tessera::eval
