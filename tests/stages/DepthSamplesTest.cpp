#include "stages/DepthSamples.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace tessera;
using namespace tessera::baker;

namespace {

ibr::Camera testCamera() {
    ibr::Intrinsics k;
    k.fx = k.fy = 200;
    k.cx = 160;
    k.cy = 120;
    k.width = 320;
    k.height = 240;
    return ibr::Camera(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1));
}

SuperpixelResult testSuperpixels() {
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(40, 120, 60));
    cv::rectangle(img, {160, 0}, {320, 240}, {200, 80, 30}, cv::FILLED);
    cv::circle(img, {80, 60}, 30, {20, 20, 230}, cv::FILLED);
    SuperpixelOptions options;
    options.regionSize = 20;
    auto r = computeSuperpixels(img, options);
    EXPECT_TRUE(r.ok());
    return std::move(r).value();
}

// A world point that projects exactly to pixel p at camera depth z.
PointObservation pointAt(const ibr::Camera& cam, std::uint64_t id, Eigen::Vector2d p, double z) {
    return PointObservation{id, cam.unproject(p, z), p};
}

}  // namespace

TEST(DepthSamples, AssignsToTheSuperpixelUnderTheProjection) {
    const ibr::Camera cam = testCamera();
    const SuperpixelResult sp = testSuperpixels();
    std::vector<PointObservation> obs = {pointAt(cam, 11, {80.3, 60.7}, 3.0),
                                         pointAt(cam, 12, {250.5, 200.5}, 5.0),
                                         pointAt(cam, 13, {251.5, 201.0}, 7.0)};
    auto r = computeDepthSamples(sp, cam, obs);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->kept, 3);
    const int disc = sp.labels.at<int>(60, 80);
    ASSERT_EQ(r->count(disc), 1);
    EXPECT_EQ(r->samples[disc][0].pointId, 11u);
    EXPECT_NEAR(r->samples[disc][0].depth, 3.0, 1e-9);
    EXPECT_NEAR(r->samples[disc][0].pixel.x(), 80.3, 1e-9);
    EXPECT_FALSE(r->samples[disc][0].synthetic);
    EXPECT_NEAR(r->medianDepth[disc], 3.0, 1e-9);
    const int a = sp.labels.at<int>(200, 250), b = sp.labels.at<int>(201, 251);
    if (a == b) {
        EXPECT_NEAR(r->medianDepth[a], 6.0, 1e-9);  // mean of the two middle depths
    }
    int total = 0;
    for (int id = 0; id < sp.count(); ++id) {
        total += r->count(id);
        if (r->count(id) == 0) {
            EXPECT_TRUE(std::isnan(r->medianDepth[id]));
        }
    }
    EXPECT_EQ(total, 3);
}

TEST(DepthSamples, DropsProjectionsFarFromTheirObservation) {
    const ibr::Camera cam = testCamera();
    const SuperpixelResult sp = testSuperpixels();
    PointObservation off = pointAt(cam, 1, {100, 100}, 4.0);
    off.pixel += Eigen::Vector2d(2.5, 0);  // recorded 2.5 px away from where it projects
    PointObservation near = pointAt(cam, 2, {100, 100}, 4.0);
    near.pixel += Eigen::Vector2d(1.0, 1.0);  // 1.41 px: kept at the default threshold
    auto r = computeDepthSamples(sp, cam, {off, near});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->droppedReprojection, 1);
    EXPECT_EQ(r->kept, 1);
    EXPECT_EQ(r->samples[sp.labels.at<int>(100, 100)].at(0).pointId, 2u);

    DepthSampleOptions loose;
    loose.maxReprojectionErrorPx = 3.0;
    auto r2 = computeDepthSamples(sp, cam, {off, near}, loose);
    ASSERT_TRUE(r2.ok());
    EXPECT_EQ(r2->kept, 2);
}

TEST(DepthSamples, DropsPointsBehindTheCameraAndOutsideTheImage) {
    const ibr::Camera cam = testCamera();
    const SuperpixelResult sp = testSuperpixels();
    // The camera centre is at world z = -1; this point is behind it.
    PointObservation behind{5, Eigen::Vector3d(0, 0, -3), Eigen::Vector2d(160, 120)};
    PointObservation outside = pointAt(cam, 6, {330, 100}, 2.0);
    PointObservation bad{7, Eigen::Vector3d(NAN, 0, 2), Eigen::Vector2d(160, 120)};
    auto r = computeDepthSamples(sp, cam, {behind, outside, bad, pointAt(cam, 8, {10, 10}, 2.0)});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->droppedBehind, 2);
    EXPECT_EQ(r->droppedOutside, 1);
    EXPECT_EQ(r->kept, 1);
}

TEST(DepthSamples, TwoViewPointsGiveWayToBetterSeenOnesInTheirSuperpixel) {
    const ibr::Camera cam = testCamera();
    const SuperpixelResult sp = testSuperpixels();
    auto seenBy = [](PointObservation o, std::uint32_t views) {
        o.views = views;
        return o;
    };
    // Superpixel A: two well-seen dense points and a two-view one at another depth.
    // Superpixel B: only two-view points. Superpixel C: an SfM point (views unknown) and a
    // two-view one. Each superpixel's points lie around its centroid.
    const int a = sp.labels.at<int>(120, 250), b = sp.labels.at<int>(220, 20), c = sp.labels.at<int>(200, 120);
    ASSERT_TRUE(a != b && b != c && a != c);
    auto near = [&](int id, double dx) {
        const Eigen::Vector2d p = sp.superpixels[id].centroid + Eigen::Vector2d(dx, dx);
        EXPECT_EQ(sp.labels.at<int>(static_cast<int>(p.y()), static_cast<int>(p.x())), id);
        return p;
    };
    const std::vector<PointObservation> obs = {
        seenBy(pointAt(cam, 1, near(a, 0), 4.0), 3), seenBy(pointAt(cam, 2, near(a, 1), 4.1), 5),
        seenBy(pointAt(cam, 3, near(a, -1), 9.0), 2), seenBy(pointAt(cam, 4, near(b, 0), 6.0), 2),
        seenBy(pointAt(cam, 5, near(b, 1), 6.2), 2),  pointAt(cam, 6, near(c, 0), 3.0),
        seenBy(pointAt(cam, 7, near(c, 1), 8.0), 2)};

    DepthSampleOptions fallback;
    fallback.minViews = 3;
    fallback.minWeakSamples = 2;
    fallback.minWellSeenShare = 0;  // this view's dense samples are mostly weak: see below
    auto r = computeDepthSamples(sp, cam, obs, fallback);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->droppedWeak, 2);
    EXPECT_EQ(r->kept, 5);
    ASSERT_EQ(r->count(a), 2);
    EXPECT_EQ(r->samples[a][0].pointId, 1u);
    EXPECT_EQ(r->samples[a][1].pointId, 2u);
    EXPECT_NEAR(r->medianDepth[a], 4.05, 1e-9);
    EXPECT_EQ(r->count(b), 2);  // all it has, and enough: kept
    ASSERT_EQ(r->count(c), 1);
    EXPECT_EQ(r->samples[c][0].pointId, 6u);

    // Two-view points are weak, and by default not a superpixel's depth even where they are
    // all it has (B).
    DepthSampleOptions strict;
    strict.minWellSeenShare = 0;
    auto s = computeDepthSamples(sp, cam, obs, strict);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->droppedWeak, 4);
    EXPECT_EQ(s->count(a), 2);
    EXPECT_EQ(s->count(b), 0);
    EXPECT_TRUE(std::isnan(s->medianDepth[b]));
    fallback.minWeakSamples = 3;  // B has 2
    auto few = computeDepthSamples(sp, cam, obs, fallback);
    ASSERT_TRUE(few.ok());
    EXPECT_EQ(few->count(b), 0);

    // By default weak samples are dropped only in a view whose dense samples are mostly well
    // seen: here 2 of 6 are (the SfM point does not count), so all stay.
    auto mostlyWeak = computeDepthSamples(sp, cam, obs);
    ASSERT_TRUE(mostlyWeak.ok());
    EXPECT_NEAR(mostlyWeak->wellSeenShare, 2.0 / 6.0, 1e-12);
    EXPECT_EQ(mostlyWeak->droppedWeak, 0);
    EXPECT_EQ(mostlyWeak->kept, 7);
    std::vector<PointObservation> moreSeen = obs;  // 16 more three-view points in A: 18 of 22
    for (int k = 0; k < 16; ++k) moreSeen.push_back(seenBy(pointAt(cam, 20u + k, near(a, 0.04 * k), 4.0), 3));
    auto mostlySeen = computeDepthSamples(sp, cam, moreSeen);
    ASSERT_TRUE(mostlySeen.ok());
    EXPECT_NEAR(mostlySeen->wellSeenShare, 18.0 / 22.0, 1e-12);
    EXPECT_EQ(mostlySeen->droppedWeak, 4);
    EXPECT_EQ(mostlySeen->count(a), 18);
    EXPECT_EQ(mostlySeen->count(b), 0);

    DepthSampleOptions bad;
    bad.minWellSeenShare = 1.5;
    EXPECT_FALSE(computeDepthSamples(sp, cam, obs, bad).ok());

    DepthSampleOptions all;
    all.minViews = 0;
    auto every = computeDepthSamples(sp, cam, obs, all);
    ASSERT_TRUE(every.ok());
    EXPECT_EQ(every->droppedWeak, 0);
    EXPECT_EQ(every->kept, 7);
    EXPECT_EQ(every->count(a), 3);
}

TEST(DepthSamples, RejectsLabelMapOfTheWrongSize) {
    ibr::Intrinsics k;
    k.width = 100;
    k.height = 100;
    const ibr::Camera cam(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    auto r = computeDepthSamples(testSuperpixels(), cam, {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("does not match"), std::string::npos);
}
