#include "tessera/ibr/BlendWeights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

using namespace tessera::ibr;

TEST(BlendWeights, PenaltyAngleAndResolution) {
    const Vec3f point{0, 0, 10};
    const Vec3f novel{0, 0, 0};
    EXPECT_NEAR(blendPenalty(point, novel, novel), 0.0f, 1e-6f);
    // Same ray, twice as far: only the resolution term, 0.1 * (20 - 10) / 20.
    EXPECT_NEAR(blendPenalty(point, Vec3f{0, 0, -10}, novel), 0.05f, 1e-6f);
    // Closer on the same ray: no resolution penalty.
    EXPECT_NEAR(blendPenalty(point, Vec3f{0, 0, 5}, novel), 0.0f, 1e-6f);
    // 45 degrees off at the same distance from the point.
    const float s = 10.0f / std::sqrt(2.0f);
    EXPECT_NEAR(blendPenalty(point, Vec3f{s, 0, 10 - s}, novel), 0.785398f, 1e-5f);
}

TEST(BlendWeights, SumToOneAndFavourTheCloserAngle) {
    const Vec3f point{0, 0, 10}, novel{0, 0, 0};
    const Vec3f inputs[4] = {{3, 0, 0}, {-1, 0, 0}, {0, 5, 0}, {-8, 0, 0}};
    float penalties[4], weights[4];
    for (int i = 0; i < 4; ++i) penalties[i] = blendPenalty(point, inputs[i], novel);
    const int used = blendWeights(penalties, 4, 2, weights);
    EXPECT_EQ(used, 2);
    EXPECT_NEAR(std::accumulate(weights, weights + 4, 0.0f), 1.0f, 1e-6f);
    EXPECT_GT(weights[1], weights[0]);  // view 1 is closer in angle than view 0
    EXPECT_EQ(weights[2], 0.0f);
    EXPECT_EQ(weights[3], 0.0f);

    // All four blended, still normalised, ordered by penalty.
    EXPECT_EQ(blendWeights(penalties, 4, 4, weights), 4);
    EXPECT_NEAR(std::accumulate(weights, weights + 4, 0.0f), 1.0f, 1e-6f);
    EXPECT_GT(weights[1], weights[0]);
    EXPECT_GT(weights[0], weights[2]);
    EXPECT_GT(weights[2], weights[3]);
}

TEST(BlendWeights, TiesAndDegenerateCounts) {
    float weights[3];
    const float equal[3] = {0.2f, 0.2f, 0.2f};
    blendWeights(equal, 3, 2, weights);  // threshold equals the penalties: tie fallback
    EXPECT_NEAR(weights[0] + weights[1] + weights[2], 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(weights[0], 0.5f);
    EXPECT_FLOAT_EQ(weights[1], 0.5f);
    EXPECT_FLOAT_EQ(weights[2], 0.0f);
    const float zero[1] = {0.0f};
    EXPECT_EQ(blendWeights(zero, 1, 4, weights), 1);
    EXPECT_FLOAT_EQ(weights[0], 1.0f);
    EXPECT_EQ(blendWeights(zero, 0, 4, weights), 0);
}

// Buehler et al.'s epipole consistency: at an input camera (penalty 0) the blend is that
// view alone, near it the view dominates, and far beyond kEpipolePenalty the weights are
// the plain 1 - P / P_thresh ones.
TEST(BlendWeights, AtItsOwnCameraAViewIsTheBlend) {
    float weights[3];
    const float atCamera[3] = {0.0f, 0.02f, 0.2f};
    blendWeights(atCamera, 3, 2, weights);
    EXPECT_GT(weights[0], 0.999f);
    EXPECT_NEAR(weights[0] + weights[1], 1.0f, 1e-6f);
    // Even a view whose superpixel explained the other photos badly: any depth gives a
    // view's own photo back at its camera.
    const float confidence[3] = {0.05f, 1.0f, 1.0f};
    blendWeights(atCamera, 3, 2, weights, confidence);
    EXPECT_GT(weights[0], 0.99f);

    // Near the camera (P = kEpipolePenalty) the factor is 2, so the view outweighs a
    // farther one it would only match without it.
    const float nearCamera[3] = {kEpipolePenalty, 0.02f, 0.2f};
    blendWeights(nearCamera, 3, 2, weights);
    const float plain0 = 1.0f - kEpipolePenalty / 0.2f, plain1 = 1.0f - 0.02f / 0.2f;
    const float e0 = plain0 * 2.0f, e1 = plain1 * (1.0f + kEpipolePenalty / 0.02f);
    EXPECT_NEAR(weights[0], e0 / (e0 + e1), 1e-6f);

    // Far from every camera (20 kEpipolePenalty and more) the factor moves the weights by
    // little (under 3 % here).
    const float far[3] = {20 * kEpipolePenalty, 30 * kEpipolePenalty, 60 * kEpipolePenalty};
    blendWeights(far, 3, 2, weights);
    const float f0 = 1.0f - 20.0f / 60.0f, f1 = 1.0f - 30.0f / 60.0f;
    EXPECT_NEAR(weights[0], f0 / (f0 + f1), 0.03f * f0 / (f0 + f1));
    EXPECT_FLOAT_EQ(epipoleFactor(0.0f), 1.0f + kEpipolePenalty / 1e-6f);  // finite
}

TEST(BlendWeights, ConfidenceFromPhotoError) {
    EXPECT_FLOAT_EQ(blendConfidence(0.0f), 1.0f);
    EXPECT_FLOAT_EQ(blendConfidence(-1.0f), 1.0f);  // not evaluated: nothing says it is wrong
    EXPECT_NEAR(blendConfidence(0.1f), std::exp(-1.0f), 1e-6f);
    EXPECT_GT(blendConfidence(0.05f), blendConfidence(0.1f));
    EXPECT_LT(blendConfidence(0.3f), 0.001f);
    EXPECT_EQ(blendConfidenceCode(0.0f), kFullConfidenceCode);
    EXPECT_EQ(blendConfidenceCode(-1.0f), kFullConfidenceCode);
    EXPECT_EQ(blendConfidenceCode(0.1f), 23);  // 63 * e^-1 = 23.2
    EXPECT_EQ(blendConfidenceCode(1.0f), 1);  // never 0: a fragment keeps a weight
}

TEST(BlendWeights, ConfidenceShiftsWeightWithinTheChosenViews) {
    // View 0 is the best by angle; its superpixel explained the other photos badly.
    const float penalties[3] = {0.1f, 0.2f, 0.4f};
    float plain[3], weighted[3];
    blendWeights(penalties, 3, 2, plain);
    const float confidence[3] = {0.05f, 1.0f, 1.0f};
    EXPECT_EQ(blendWeights(penalties, 3, 2, weighted, confidence), 2);
    EXPECT_GT(plain[0], plain[1]);
    EXPECT_LT(weighted[0], weighted[1]);
    EXPECT_NEAR(weighted[0] + weighted[1], 1.0f, 1e-6f);
    EXPECT_EQ(weighted[2], 0.0f);  // the choice is by penalty alone
    // w = (1 - p / p3) * c * epipoleFactor(p), normalised: 0.75 * 0.05 * 1.05 against
    // 0.5 * 1.025.
    const float w0 = 0.75f * 0.05f * (1.0f + kEpipolePenalty / 0.1f);
    const float w1 = 0.5f * (1.0f + kEpipolePenalty / 0.2f);
    EXPECT_NEAR(weighted[0], w0 / (w0 + w1), 1e-6f);
    // Equal confidence is the plain blend.
    const float same[3] = {0.4f, 0.4f, 0.4f};
    blendWeights(penalties, 3, 2, weighted, same);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(weighted[i], plain[i], 1e-6f);
}

TEST(BlendWeights, ALoneViewShowsTheFillExceptAtItsOwnCamera) {
    // Far from the view the fill takes 1 - kLoneViewOpacity; at its camera none; in between
    // it fades in linearly up to kOpacityFadePenalty.
    EXPECT_FLOAT_EQ(loneViewOpacity(0.3f), kLoneViewOpacity);
    EXPECT_FLOAT_EQ(loneViewOpacity(kOpacityFadePenalty), kLoneViewOpacity);
    EXPECT_FLOAT_EQ(loneViewOpacity(0.0f), 1.0f);
    EXPECT_NEAR(loneViewOpacity(0.5f * kOpacityFadePenalty), 1.0f - 0.5f * (1.0f - kLoneViewOpacity),
                1e-6f);
    EXPECT_FLOAT_EQ(loneViewOpacity(-1.0f), 1.0f);  // a penalty is never negative; clamped
    EXPECT_GT(kLoneViewOpacity, 0.0f);               // never a hole
    EXPECT_LT(kLoneViewOpacity, 1.0f);
}

TEST(BlendWeights, OpacityIsTheBestBlendedConfidence) {
    // Far from every view (penalties beyond kOpacityFadePenalty) the opacity is the best
    // confidence among the blended views.
    const float penalties[3] = {0.1f, 0.2f, 0.4f};
    float weights[3];
    // The third view is consistent but not blended: it does not make the pixel opaque.
    const float confidence[3] = {0.05f, 0.3f, 1.0f};
    blendWeights(penalties, 3, 2, weights, confidence);
    EXPECT_FLOAT_EQ(blendOpacity(weights, confidence, penalties, 3), 0.3f);
    // One consistent view among the blended ones is enough.
    const float oneGood[3] = {0.05f, 1.0f, 0.01f};
    blendWeights(penalties, 3, 2, weights, oneGood);
    EXPECT_FLOAT_EQ(blendOpacity(weights, oneGood, penalties, 3), 1.0f);
    // A lone misplaced fragment is mostly the fill.
    const float lone[1] = {0.02f};
    blendWeights(penalties, 1, 2, weights, lone);
    EXPECT_NEAR(blendOpacity(weights, lone, penalties, 1), 0.02f, 1e-6f);
    // At its own camera a view's fragment is opaque whatever its confidence, and half way to
    // the fade penalty half of its inconsistency shows.
    const float atCamera[1] = {0.0f}, halfWay[1] = {0.5f * kOpacityFadePenalty};
    blendWeights(atCamera, 1, 2, weights, lone);
    EXPECT_FLOAT_EQ(blendOpacity(weights, lone, atCamera, 1), 1.0f);
    EXPECT_NEAR(blendOpacity(weights, lone, halfWay, 1), 1.0f - 0.98f * 0.5f, 1e-6f);
    // No blended view: nothing covers the pixel.
    const float zero[2] = {0.0f, 0.0f};
    EXPECT_FLOAT_EQ(blendOpacity(zero, confidence, penalties, 2), 0.0f);
}

TEST(BlendWeights, AgreementOfTheBlendedColours) {
    const Vec3f grey{0.5f, 0.5f, 0.5f}, lighter{0.6f, 0.6f, 0.6f}, red{0.9f, 0.1f, 0.1f};
    const float halves[2] = {0.5f, 0.5f};
    const Vec3f same[2] = {grey, grey};
    EXPECT_FLOAT_EQ(blendAgreement(halves, same, 2), 1.0f);
    // 0.1 apart per channel, equal weights: each is 0.05 from the mean, spread 3 * 0.0025.
    const Vec3f near[2] = {grey, lighter};
    EXPECT_NEAR(blendAgreement(halves, near, 2), std::exp(-0.0025f / kAgreementMse), 1e-6f);
    // A view that sees something else entirely: the pixel is mostly the fill.
    const Vec3f apart[2] = {grey, red};
    EXPECT_LT(blendAgreement(halves, apart, 2), 0.001f);
    // A view with no weight does not count, nor does a single view.
    const float one[2] = {1.0f, 0.0f};
    EXPECT_FLOAT_EQ(blendAgreement(one, apart, 2), 1.0f);
    EXPECT_FLOAT_EQ(blendAgreement(one, apart, 1), 1.0f);
    // More weight on one side spreads less.
    const float skewed[2] = {0.9f, 0.1f};
    EXPECT_GT(blendAgreement(skewed, near, 2), blendAgreement(halves, near, 2));
}

// Two photos of one surface, one taken 20 % brighter: with their exposures divided out they
// agree; as the photos have them they disagree as any two colours 0.1 apart do. A colour
// difference that the exposures do not explain still counts.
TEST(BlendWeights, AgreementDividesOutEachViewsExposure) {
    const float halves[2] = {0.5f, 0.5f};
    const Vec3f grey{0.5f, 0.5f, 0.5f}, brighter{0.6f, 0.6f, 0.6f}, red{0.6f, 0.1f, 0.1f};
    const Vec3f exposures[2] = {{1.0f, 1.0f, 1.0f}, {1.2f, 1.2f, 1.2f}};
    const Vec3f lit[2] = {grey, brighter};
    EXPECT_NEAR(blendAgreement(halves, lit, 2, exposures), 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(blendAgreement(halves, lit, 2, nullptr), blendAgreement(halves, lit, 2));
    EXPECT_LT(blendAgreement(halves, lit, 2), 0.5f);
    const Vec3f other[2] = {grey, red};
    EXPECT_LT(blendAgreement(halves, other, 2, exposures), 0.001f);
    // Per channel: a warmer white balance is an exposure too.
    const Vec3f warm[2] = {{1.0f, 1.0f, 1.0f}, {1.2f, 1.0f, 0.8f}};
    const Vec3f warmed[2] = {grey, {0.6f, 0.5f, 0.4f}};
    EXPECT_NEAR(blendAgreement(halves, warmed, 2, warm), 1.0f, 1e-6f);
}

TEST(BlendWeights, SurfaceDepthSkipsALoneFragmentInFront) {
    const float inf = std::numeric_limits<float>::infinity();
    // One view's misplaced fragment at 2, three views agree on the wall at 10-11.
    const float floater[5] = {10.5f, 2.0f, 10.0f, 11.0f, inf};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(floater, 5, 0.3f), 10.0f);
    // Two views agreeing in front are a real surface: the nearest of them.
    const float front[4] = {2.0f, 10.0f, 2.2f, 10.5f};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(front, 4, 0.3f), 2.0f);
    // No two agree: the nearest, as a plain depth test.
    const float apart[3] = {5.0f, 2.0f, 9.0f};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(apart, 3, 0.3f), 2.0f);
    // One layer, none, and the uncovered marker of the layers (1e30).
    const float one[2] = {7.0f, 1e30f};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(one, 2, 0.3f), 7.0f);
    EXPECT_GE(blendSurfaceDepth(one + 1, 1, 0.3f), 1e30f);
    EXPECT_GE(blendSurfaceDepth(one, 0, 0.3f), 1e30f);
    // The tolerance is relative to the nearer of the two: 10 and 13 agree at 0.3, 10 and 13.1 not.
    const float edge[3] = {13.0f, 10.0f, 1.0f};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(edge, 3, 0.3f), 10.0f);
    const float beyond[3] = {13.1f, 10.0f, 1.0f};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(beyond, 3, 0.3f), 1.0f);
}

TEST(BlendWeights, AViewSeesPastAPointOnlyWhereAllItDrawsIsBeyondIt) {
    // The view's nearest depth at the point's pixel against the point's depth in that view.
    EXPECT_TRUE(seesPast(14.0f, 10.0f, 0.3f));
    EXPECT_FALSE(seesPast(13.0f, 10.0f, 0.3f));  // within the tolerance: it may see the point
    EXPECT_FALSE(seesPast(5.0f, 10.0f, 0.3f));   // something in front: the point is hidden there
    EXPECT_FALSE(seesPast(-1.0f, 10.0f, 0.3f));  // no depth there: no evidence
    // In a frame of 4 layers two views refute a fragment, one does not, nor do two a
    // well-explained one; of 8 layers it takes 3.
    EXPECT_TRUE(refutedFragment(2, 4, 0.1f));
    EXPECT_TRUE(refutedFragment(3, 4, kRefutableConfidence - 0.01f));
    EXPECT_FALSE(refutedFragment(1, 4, 0.1f));
    EXPECT_FALSE(refutedFragment(2, 4, kRefutableConfidence));
    EXPECT_EQ(refutingViews(1), 2);
    EXPECT_EQ(refutingViews(6), 2);
    EXPECT_EQ(refutingViews(8), 3);
    EXPECT_FALSE(refutedFragment(2, 8, 0.1f));
    EXPECT_TRUE(refutedFragment(3, 8, 0.1f));
}

TEST(BlendWeights, VisibleSurfaceLeavesOutRefutedFragments) {
    const float inf = std::numeric_limits<float>::infinity();
    const bool none[5] = {false, false, false, false, false};
    // Nothing refuted: blendSurfaceDepth's surface, whatever the depths.
    const float floater[5] = {10.5f, 2.0f, 10.0f, 11.0f, inf};
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(floater, 5, 0.3f, none), 10.0f);
    const float apart[3] = {5.0f, 2.0f, 9.0f};
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(apart, 3, 0.3f, none), 2.0f);
    // Two layers agree on a surface in front that the other views see past: the wall behind.
    const float pair[4] = {2.0f, 10.0f, 2.2f, 10.5f};
    const bool pairRefuted[4] = {true, false, true, false};
    EXPECT_FLOAT_EQ(blendSurfaceDepth(pair, 4, 0.3f), 2.0f);
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(pair, 4, 0.3f, pairRefuted), 10.0f);
    // No two agree and the nearest is refuted: the nearest one that is not.
    const bool nearestRefuted[3] = {false, true, false};
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(apart, 3, 0.3f, nearestRefuted), 5.0f);
    // An agreed surface that is not refuted wins over a nearer lone one.
    const float mixed[4] = {3.0f, 6.0f, 6.5f, 20.0f};
    const bool wallRefuted[4] = {false, false, false, true};
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(mixed, 4, 0.3f, wallRefuted), 6.0f);
    // Everything refuted: the rule without the test.
    const bool all[3] = {true, true, true};
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(apart, 3, 0.3f, all), 2.0f);
    // The layers agree (one surface, within the tolerance): a refuted flag changes nothing,
    // as in the shader, which tests only where the layers disagree.
    const float wall[3] = {10.0f, 11.0f, 12.0f};
    const bool wallAll[3] = {true, false, false};
    EXPECT_FLOAT_EQ(blendVisibleSurfaceDepth(wall, 3, 0.3f, wallAll), 10.0f);
    // Uncovered pixels stay uncovered.
    const float hole[2] = {1e30f, inf};
    EXPECT_GE(blendVisibleSurfaceDepth(hole, 2, 0.3f, none), 1e30f);
}
