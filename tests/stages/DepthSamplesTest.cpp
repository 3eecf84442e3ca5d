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

TEST(DepthSamples, RejectsLabelMapOfTheWrongSize) {
    ibr::Intrinsics k;
    k.width = 100;
    k.height = 100;
    const ibr::Camera cam(k, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    auto r = computeDepthSamples(testSuperpixels(), cam, {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("does not match"), std::string::npos);
}
