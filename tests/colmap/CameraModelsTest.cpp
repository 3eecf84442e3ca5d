// Project -> unproject round trips for every camera model with realistic parameters.
#include <gtest/gtest.h>

#include "colmap/CameraModels.h"

namespace tessera::colmap {
namespace {

Camera cameraFor(CameraModel model) {
    Camera camera;
    camera.model = model;
    camera.width = 1600;
    camera.height = 1200;
    const double f = 1100;
    const double fy = 1120;
    const double cx = 801.5;
    const double cy = 598.25;
    switch (model) {
        case CameraModel::SimplePinhole:
            camera.params = {f, cx, cy};
            break;
        case CameraModel::Pinhole:
            camera.params = {f, fy, cx, cy};
            break;
        case CameraModel::SimpleRadial:
            camera.params = {f, cx, cy, -0.12};
            break;
        case CameraModel::Radial:
            camera.params = {f, cx, cy, -0.15, 0.03};
            break;
        case CameraModel::OpenCV:
            camera.params = {f, fy, cx, cy, -0.2, 0.05, 0.001, -0.0005};
            break;
        case CameraModel::OpenCVFisheye:
            camera.params = {600, 601, cx, cy, 0.05, -0.01, 0.002, -0.0003};
            break;
        case CameraModel::FullOpenCV:
            camera.params = {f, fy, cx, cy, -0.2, 0.05, 0.001, -0.0005, 0.01, 0.02, -0.01, 0.003};
            break;
        case CameraModel::FOV:
            camera.params = {f, fy, cx, cy, 0.9};
            break;
        case CameraModel::SimpleRadialFisheye:
            camera.params = {600, cx, cy, 0.04};
            break;
        case CameraModel::RadialFisheye:
            camera.params = {600, cx, cy, 0.04, -0.005};
            break;
        case CameraModel::ThinPrismFisheye:
            camera.params = {600,    601,     cx,    cy,      0.05,   -0.01,
                             0.0008, -0.0004, 0.002, -0.0003, 0.0005, -0.0002};
            break;
    }
    return camera;
}

class EveryModel : public ::testing::TestWithParam<int> {};

TEST_P(EveryModel, ProjectUnprojectRoundTrip) {
    const Camera camera = cameraFor(static_cast<CameraModel>(GetParam()));
    ASSERT_EQ(camera.params.size(), static_cast<size_t>(cameraModelParamCount(camera.model)));
    double worstPixel = 0;
    double worstNormalized = 0;
    int moved = 0;
    for (int gy = 0; gy <= 10; ++gy) {
        for (int gx = 0; gx <= 10; ++gx) {
            // Pixels over the whole image, corners included.
            const Eigen::Vector2d pixel(camera.width * gx / 10.0, camera.height * gy / 10.0);
            const auto normalized = unprojectPixel(camera, pixel);
            ASSERT_TRUE(normalized.has_value()) << "pixel " << pixel.transpose();
            const Eigen::Vector2d back = projectNormalized(camera, *normalized);
            worstPixel = std::max(worstPixel, (back - pixel).norm());
            // And normalized -> pixel -> normalized.
            const auto again = unprojectPixel(camera, back);
            ASSERT_TRUE(again.has_value());
            worstNormalized = std::max(worstNormalized, (*again - *normalized).norm());
            const PinholeIntrinsics k = pinholeIntrinsics(camera);
            const Eigen::Vector2d pinhole(k.fx * normalized->x() + k.cx,
                                          k.fy * normalized->y() + k.cy);
            if ((pinhole - pixel).norm() > 1.0) ++moved;
        }
    }
    EXPECT_LT(worstPixel, 1e-6) << cameraModelName(camera.model);
    EXPECT_LT(worstNormalized, 1e-9) << cameraModelName(camera.model);
    // Distorted models really distort (the test is not passing through the identity).
    if (isPinholeModel(camera.model))
        EXPECT_EQ(moved, 0);
    else
        EXPECT_GT(moved, 0) << cameraModelName(camera.model);
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         ::testing::Range(0, static_cast<int>(CameraModel::ThinPrismFisheye) + 1),
                         [](const auto& testInfo) {
                             return std::string(
                                 cameraModelName(static_cast<CameraModel>(testInfo.param)));
                         });

TEST(CameraModels, PinholeIntrinsicsAndProjection) {
    Camera camera = cameraFor(CameraModel::Pinhole);
    const PinholeIntrinsics k = pinholeIntrinsics(camera);
    EXPECT_TRUE(k.exact);
    EXPECT_EQ(k.fx, 1100);
    EXPECT_EQ(k.fy, 1120);
    EXPECT_EQ(k.cx, 801.5);
    EXPECT_EQ(k.cy, 598.25);
    const auto pixel = projectCameraPoint(camera, Eigen::Vector3d(0.2, -0.1, 2));
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x(), 1100 * 0.1 + 801.5, 1e-12);
    EXPECT_NEAR(pixel->y(), -1120 * 0.05 + 598.25, 1e-12);
    EXPECT_FALSE(projectCameraPoint(camera, Eigen::Vector3d(0, 0, -1)).has_value());
    const PinholeIntrinsics single = pinholeIntrinsics(cameraFor(CameraModel::SimpleRadial));
    EXPECT_FALSE(single.exact);
    EXPECT_EQ(single.fx, single.fy);
}

}  // namespace
}  // namespace tessera::colmap
