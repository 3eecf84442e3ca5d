#include "TestCameras.h"
#include "tessera/ibr/Quad.h"

#include <gtest/gtest.h>

using namespace tessera::ibr;
using Eigen::Vector2d;
using Eigen::Vector3d;

TEST(Quad, PixelBoxFromPixels) {
    const PixelBox b = PixelBox::fromPixels(10, 20, 29, 39);
    EXPECT_DOUBLE_EQ(b.width(), 20);
    EXPECT_DOUBLE_EQ(b.height(), 20);
    EXPECT_EQ(b.corners()[2], Vector2d(30, 40));
    EXPECT_EQ(b.centre(), Vector2d(20, 30));
}

TEST(Quad, PlanQuadProjectsBackOntoTheBox) {
    const Camera cam = test::lookAt(Vector3d(0.2, -0.1, -1), Vector3d(0, 0, 4));
    const Plane plane =
        Plane{Vector3d(0.3, -0.2, -1).normalized(), 0}.orientedTowards(cam.centre());
    const Plane p{plane.normal, -plane.normal.dot(Vector3d(0, 0, 4))};
    const PixelBox box = PixelBox::fromPixels(300, 200, 339, 229);
    const auto quad = backProjectBox(cam, box, p);
    ASSERT_TRUE(quad) << quad.error().message;
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(p.signedDistance(quad->corners[i]), 0, 1e-9);
        const auto px = cam.project(quad->corners[i]);
        ASSERT_TRUE(px);
        EXPECT_LT((*px - box.corners()[i]).norm(), 1e-8);
    }
}

TEST(Quad, FplanQuadLiesAtTheDepth) {
    const Camera cam = test::lookAt(Vector3d(1, 0, 0), Vector3d(0, 0.5, 6));
    const PixelBox box = PixelBox::fromPixels(0, 0, 19, 19);
    const auto quad = backProjectBoxFronto(cam, box, 3.5);
    ASSERT_TRUE(quad);
    const Plane fronto = frontoParallelPlane(cam, 3.5);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(cam.depthOf(quad->corners[i]), 3.5, 1e-9);
        EXPECT_NEAR(fronto.signedDistance(quad->corners[i]), 0, 1e-9);
        EXPECT_LT((*cam.project(quad->corners[i]) - box.corners()[i]).norm(), 1e-8);
    }
    EXPECT_FALSE(backProjectBoxFronto(cam, box, 0));
    EXPECT_FALSE(backProjectBoxFronto(cam, box, -1));
    EXPECT_FALSE(backProjectBoxFronto(cam, box, NAN));
}

TEST(Quad, FailsForParallelOrBehindPlanes) {
    const Camera cam = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const PixelBox box = PixelBox::fromPixels(300, 220, 339, 259);
    // The plane y = 1 is parallel to the rays of image row v = 240 (the box's top edge).
    const Plane floor{Vector3d(0, 1, 0), -1};
    const auto parallel = backProjectBox(cam, PixelBox::fromPixels(300, 240, 339, 259), floor);
    ASSERT_FALSE(parallel);
    EXPECT_NE(parallel.error().message.find("parallel"), std::string::npos);
    const Plane behind{Vector3d(0, 0, 1), 5};  // z = -5
    const auto r = backProjectBox(cam, box, behind);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("behind"), std::string::npos);
    EXPECT_NE(r.error().message.find("corner"), std::string::npos);
}

TEST(Quad, HomographyMatchesProjectionThroughThePlane) {
    const Camera from = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const Camera to = test::lookAt(Vector3d(0.6, -0.2, 0.3), Vector3d(0.1, 0, 5));
    const Plane plane = Plane{Vector3d(0.2, 0.1, -1).normalized(), 0};
    const Plane p{plane.normal, -plane.normal.dot(Vector3d(0, 0, 5))};
    const auto h = planeHomography(from, to, p);
    ASSERT_TRUE(h) << h.error().message;
    const PixelBox box = PixelBox::fromPixels(250, 180, 289, 219);
    const auto quad = backProjectBox(from, box, p);
    ASSERT_TRUE(quad);
    for (std::size_t i = 0; i < 4; ++i) {
        const auto viaH = applyHomography(*h, box.corners()[i]);
        const auto viaQuad = to.project(quad->corners[i]);
        ASSERT_TRUE(viaH && viaQuad);
        EXPECT_LT((*viaH - *viaQuad).norm(), 1e-7);
    }
    // The identity between a camera and itself.
    const auto self = planeHomography(from, from, p);
    ASSERT_TRUE(self);
    EXPECT_LT((*self - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    // A plane through the source centre is degenerate.
    EXPECT_FALSE(planeHomography(from, to, Plane{Vector3d(1, 0, 0), 0}));
}
