#include "TestCameras.h"
#include "tessera/ibr/Plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace tessera::ibr;
using Eigen::Vector3d;

namespace {

double angleDeg(const Vector3d& a, const Vector3d& b) {
    return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 /
           std::numbers::pi;
}

// Points on the plane through `origin` with normal `n`, Gaussian noise `sigma` along the
// normal, and a fraction of outliers scattered in depth.
std::vector<Vector3d> noisyPlane(const Vector3d& origin, const Vector3d& n, int count, double sigma,
                                 double outlierFraction, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1, 1);
    std::normal_distribution<double> noise(0, sigma);
    const Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    std::vector<Vector3d> pts;
    for (int i = 0; i < count; ++i) {
        Vector3d p = origin + uni(rng) * u + uni(rng) * v + noise(rng) * n;
        if (i < int(outlierFraction * count))
            p += Vector3d(0, 0, 1) * (0.3 + 1.5 * std::abs(uni(rng))) * (i % 2 ? 1 : -1);
        pts.push_back(p);
    }
    return pts;
}

}  // namespace

TEST(Plane, SignedDistanceAndOrientation) {
    const Plane p{Vector3d(0, 0, 1), -2};  // z = 2
    EXPECT_DOUBLE_EQ(p.signedDistance(Vector3d(5, 1, 3)), 1);
    const Plane q = p.orientedTowards(Vector3d(0, 0, 0));
    EXPECT_LT(q.normal.z(), 0);
    EXPECT_GT(q.signedDistance(Vector3d::Zero()), 0);
}

TEST(Plane, LeastSquaresExactAndDegenerate) {
    const Vector3d n = Vector3d(0.2, -0.3, 1).normalized();
    const auto pts = noisyPlane(Vector3d(0, 0, 4), n, 50, 0.0, 0.0, 3);
    const auto p = fitPlaneLeastSquares(pts);
    ASSERT_TRUE(p);
    EXPECT_LT(angleDeg(p->normal, n), 1e-6);
    for (const auto& x : pts) EXPECT_NEAR(p->signedDistance(x), 0, 1e-9);
    const std::vector<Vector3d> line{Vector3d(0, 0, 1), Vector3d(1, 1, 1), Vector3d(2, 2, 1)};
    EXPECT_FALSE(fitPlaneLeastSquares(line));
    EXPECT_FALSE(fitPlaneLeastSquares(std::span(line).first(2)));
    const std::vector<Vector3d> nan{Vector3d(0, 0, 1), Vector3d(1, 0, 1), Vector3d(0, NAN, 1)};
    EXPECT_FALSE(fitPlaneLeastSquares(nan));
}

TEST(Plane, RansacRecoversNoisyPlaneWith30PercentOutliers) {
    const Camera cam = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const Vector3d n = Vector3d(0.3, 0.1, -1).normalized();
    auto pts = noisyPlane(Vector3d(0, 0, 5), n, 100, 0.005, 0.3, 7);
    PlaneRansacOptions opt;
    opt.inlierThreshold = 0.005;  // 2.5 cm at 5 m: five sigma
    const auto fit = fitPlaneRansac(cam, pts, opt);
    ASSERT_TRUE(fit) << fit.error().message;
    EXPECT_LT(angleDeg(fit->plane.normal, n), 2.0);
    EXPECT_NEAR(fit->inlierRatio, 0.7, 0.06);
    EXPECT_GT(fit->plane.signedDistance(cam.centre()), 0);  // faces the camera
    EXPECT_LT(fit->rmsResidual, 0.01);
    // Outliers are the first 30: few of them may be inliers.
    int outlierInliers = 0;
    for (int i : fit->inliers) outlierInliers += i < 30;
    EXPECT_LE(outlierInliers, 2);

    // Deterministic: same input and seed -> the same plane, bit for bit.
    const auto again = fitPlaneRansac(cam, pts, opt);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->plane.normal, fit->plane.normal);
    EXPECT_EQ(again->plane.d, fit->plane.d);
    EXPECT_EQ(again->inliers, fit->inliers);
}

TEST(Plane, RansacRejectsTooFewPointsAndScatteredClouds) {
    const Camera cam = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const auto few = noisyPlane(Vector3d(0, 0, 5), Vector3d::UnitZ(), 4, 0, 0, 1);
    EXPECT_FALSE(fitPlaneRansac(cam, few));

    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1, 1);
    std::vector<Vector3d> cloud;
    for (int i = 0; i < 60; ++i) cloud.emplace_back(uni(rng), uni(rng), 5 + uni(rng));
    const auto fit = fitPlaneRansac(cam, cloud);
    ASSERT_FALSE(fit);
    EXPECT_NE(fit.error().message.find("inlier"), std::string::npos);

    std::vector<Vector3d> bad(10, Vector3d(NAN, 0, 1));
    EXPECT_FALSE(fitPlaneRansac(cam, bad));
}

TEST(Plane, GrazingAngle) {
    const Camera cam = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const Eigen::Vector2d centre(320, 240);
    const Plane facing{Vector3d(0, 0, -1), 5};
    EXPECT_NEAR(viewingAngleDegrees(facing, cam, centre), 0, 1e-6);
    EXPECT_FALSE(isGrazing(facing, cam, centre));
    const double tilt = 85 * std::numbers::pi / 180;
    const Plane steep{Vector3d(std::sin(tilt), 0, -std::cos(tilt)), 5 * std::cos(tilt)};
    EXPECT_NEAR(viewingAngleDegrees(steep, cam, centre), 85, 1e-6);
    EXPECT_TRUE(isGrazing(steep, cam, centre, 80));
    EXPECT_FALSE(isGrazing(steep, cam, centre, 89));
}
