#include <gtest/gtest.h>

#include "bake/SuperpixelScale.h"

using tessera::baker::SuperpixelScaleOptions;
using tessera::baker::SuperpixelScaleSurvey;

namespace {

// A view of w x h pixels with `density` well-seen samples a pixel.
void addViews(SuperpixelScaleSurvey& survey, int views, int w, int h, double density) {
    for (int v = 0; v < views; ++v)
        survey.addView(w, h, static_cast<uint64_t>(density * w * h));
}

// The size chosen for 10 such views.
int chosenSizeFor(int w, int h, double density) {
    SuperpixelScaleSurvey survey;
    addViews(survey, 10, w, h, density);
    return survey.chosenSize();
}

}  // namespace

TEST(SuperpixelScale, ReferencePhotosKeepTheReferenceSize) {
    SuperpixelScaleSurvey survey;
    addViews(survey, 20, 1536, 1024, 0.5);
    EXPECT_EQ(survey.chosenSize(), 24);
}

TEST(SuperpixelScale, SmallerPhotosWithDenseDepthGetSmallerSuperpixels) {
    // A quarter of the reference's pixels: half its edge length.
    EXPECT_EQ(chosenSizeFor(768, 512, 0.5), 12);
    // An eighth of LLFF's full-size photos: the floor's neighbourhood, never under it.
    EXPECT_EQ(chosenSizeFor(504, 378, 0.5), 8);
    EXPECT_EQ(chosenSizeFor(160, 120, 0.5), 8);
}

TEST(SuperpixelScale, SparseDepthKeepsSuperpixelsThatHoldTheirSamples) {
    // 0.02 samples a pixel: 20 samples need about 32 px squares, over the reference: 24.
    EXPECT_EQ(chosenSizeFor(504, 378, 0.02), 24);
    // In between, the size that holds minSamples: sqrt(20 / 0.125) = 12.6.
    SuperpixelScaleSurvey medium;
    addViews(medium, 10, 504, 378, 0.125);
    EXPECT_EQ(medium.chosenSize(), 13);
    EXPECT_NEAR(medium.sampleSize(), 12.65, 0.01);
    EXPECT_NEAR(medium.resolutionSize(), 8.35, 0.01);
    // No samples at all, or no views: the reference size.
    SuperpixelScaleSurvey none;
    addViews(none, 4, 504, 378, 0.0);
    EXPECT_EQ(none.chosenSize(), 24);
    EXPECT_EQ(SuperpixelScaleSurvey{}.chosenSize(), 24);
}

TEST(SuperpixelScale, DoesNotDependOnTheOrderOfTheViews) {
    SuperpixelScaleSurvey a, b;
    a.addView(640, 480, 100000);
    a.addView(320, 240, 1000);
    b.addView(320, 240, 1000);
    b.addView(640, 480, 100000);
    EXPECT_EQ(a.chosenSize(), b.chosenSize());
    EXPECT_EQ(a.describe(), b.describe());
}

TEST(SuperpixelScale, DescribesHowItChose) {
    SuperpixelScaleSurvey survey;
    addViews(survey, 3, 504, 378, 0.317);
    EXPECT_EQ(survey.describe(), "8 px (0.19 MP views: 8.4 px; 0.317 well-seen dense samples a pixel: 8.0 px hold 20)");
}

TEST(SuperpixelScale, EmptyViewsAreIgnored) {
    SuperpixelScaleSurvey survey;
    survey.addView(0, 100, 50);
    survey.addView(100, -1, 50);
    EXPECT_EQ(survey.meanViewPixels(), 0.0);
    EXPECT_EQ(survey.chosenSize(), 24);
}
