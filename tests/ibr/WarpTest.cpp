#include "TestCameras.h"
#include "tessera/ibr/Warp.h"

#include <gtest/gtest.h>

#include <random>

using namespace tessera::ibr;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A full square superpixel at (minX, minY), size x size pixels.
WarpMesh squareMesh(int minX, int minY, int size, double cell) {
    auto mesh = buildWarpMesh([](int, int) { return true; }, minX, minY, minX + size - 1,
                              minY + size - 1, cell);
    EXPECT_TRUE(mesh);
    return *mesh;
}

std::vector<Vector2d> randomPixels(const PixelBox& box, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(box.x0 + 0.5, box.x1 - 0.5),
        uy(box.y0 + 0.5, box.y1 - 0.5);
    std::vector<Vector2d> out;
    for (int i = 0; i < count; ++i) out.emplace_back(ux(rng), uy(rng));
    return out;
}

}  // namespace

TEST(WarpMesh, LShapedMaskKeepsTheRightCells) {
    // 30 x 30 box, 10 px cells: the L is the left column and the bottom row of cells.
    const int x0 = 100, y0 = 50;
    auto inL = [&](int x, int y) { return x - x0 < 10 || y - y0 >= 20; };
    const auto mesh = buildWarpMesh(inL, x0, y0, x0 + 29, y0 + 29, 10);
    ASSERT_TRUE(mesh) << mesh.error().message;
    EXPECT_EQ(mesh->cols, 3);
    EXPECT_EQ(mesh->rows, 3);
    EXPECT_EQ(mesh->triangles.size(), 10u);
    EXPECT_EQ(mesh->vertices.size(), 12u);  // 2 x 4 along the left, 2 x 2 more at the bottom
    const std::vector<int> kept{1, -1, -1, 1, -1, -1, 1, 1, 1};
    for (std::size_t c = 0; c < 9; ++c) EXPECT_EQ(mesh->cellTriangle[c] >= 0, kept[c] == 1) << c;
    EXPECT_EQ(mesh->vertices.front(), Vector2d(100, 50));
    EXPECT_EQ(mesh->vertices.back(), Vector2d(130, 80));
    for (const auto& v : mesh->vertices)
        EXPECT_FALSE(v.x() > 120.5 && v.y() < 69.5);  // no top-right vertex
    for (const auto& t : mesh->triangles)
        for (auto i : t) EXPECT_LT(i, mesh->vertices.size());

    // The same from a bitmap, and a single pixel keeps its cell.
    std::vector<std::uint8_t> bits(30 * 30, 0);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x) bits[std::size_t(y * 30 + x)] = inL(x0 + x, y0 + y);
    bits[std::size_t(5 * 30 + 25)] = 1;  // one pixel in the top-right cell
    const auto fromBits = buildWarpMesh(bits, x0, y0, x0 + 29, y0 + 29, 10);
    ASSERT_TRUE(fromBits);
    EXPECT_EQ(fromBits->triangles.size(), 12u);
    EXPECT_GE(fromBits->cellTriangle[2], 0);
}

TEST(WarpMesh, RejectsBadInput) {
    auto all = [](int, int) { return true; };
    EXPECT_FALSE(buildWarpMesh(all, 10, 10, 9, 20, 10));
    EXPECT_FALSE(buildWarpMesh(all, 0, 0, 9, 9, 0));
    EXPECT_FALSE(buildWarpMesh([](int, int) { return false; }, 0, 0, 9, 9, 5));
    EXPECT_FALSE(buildWarpMesh(std::vector<std::uint8_t>(10, 1), 0, 0, 9, 9, 5));
    EXPECT_FALSE(buildWarpMesh(all, 0, 0, 1 << 20, 1 << 20, 1));
}

TEST(WarpSystem, PlanarSamplesFollowThePlaneHomography) {
    const Camera source = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const Camera target = test::lookAt(Vector3d(0.4, -0.15, 0.2), Vector3d(0.1, 0, 5));
    const Plane plane{Vector3d(0.25, -0.1, -1).normalized(), 0};
    const Plane p{plane.normal, -plane.normal.dot(Vector3d(0, 0, 5))};
    const auto h = planeHomography(source, target, p);
    ASSERT_TRUE(h);

    const WarpMesh mesh = squareMesh(300, 200, 30, 10);
    const auto sources = randomPixels(mesh.box, 20, 11);
    std::vector<Vector2d> targets;
    std::vector<Vector3d> world;
    for (const auto& s : sources) {
        auto x = intersectPixelRay(source, s, p);
        ASSERT_TRUE(x);
        world.push_back(*x);
        targets.push_back(*target.project(*x));
    }
    const auto sys = WarpSystem::build(mesh, sources);
    ASSERT_TRUE(sys) << sys.error().message;
    const auto warped = sys->solve(targets);
    ASSERT_TRUE(warped);
    double worst = 0;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        worst = std::max(worst, ((*warped)[v] - *applyHomography(*h, mesh.vertices[v])).norm());
    EXPECT_LT(worst, 0.5);
    // The mesh really moved (the test is not trivially satisfied).
    EXPECT_GT(((*warped)[0] - mesh.vertices[0]).norm(), 10.0);
    // Points inside map through the warped mesh close to the homography too.
    for (const auto& s : randomPixels(mesh.box, 10, 12))
        EXPECT_LT((warpPoint(mesh, *warped, s) - *applyHomography(*h, s)).norm(), 0.5);

    const auto depth = medianDepth(target, world);
    ASSERT_TRUE(depth);
    int below = 0;
    for (const auto& x : world) below += target.depthOf(x) < *depth;
    EXPECT_EQ(below, 10);
}

TEST(WarpSystem, OneSampleTranslatesRigidly) {
    const WarpMesh mesh = squareMesh(40, 40, 20, 10);
    const std::vector<Vector2d> sources{Vector2d(47.3, 52.1)};
    const auto sys = WarpSystem::build(mesh, sources);
    ASSERT_TRUE(sys);
    const Vector2d shift(5.5, -3.25);
    const std::vector<Vector2d> targets{sources[0] + shift};
    const auto warped = sys->solve(targets);
    ASSERT_TRUE(warped);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        EXPECT_LT(((*warped)[v] - (mesh.vertices[v] + shift)).norm(), 1e-6);

    // No sample at all: well-posed, the mesh stays.
    const auto empty = WarpSystem::build(mesh, {});
    ASSERT_TRUE(empty);
    const auto still = empty->solve({});
    ASSERT_TRUE(still);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        EXPECT_LT(((*still)[v] - mesh.vertices[v]).norm(), 1e-9);
}

TEST(WarpSystem, SampleWeightsPullProportionally) {
    // Two samples at one place with different targets act as one sample at their weighted
    // mean target: a real sample (weight 1) pulls four times as hard as a synthetic one.
    const WarpMesh mesh = squareMesh(0, 0, 20, 10);
    const Vector2d s(8, 13);
    const std::vector<Vector2d> sources{s, s};
    const auto sys = WarpSystem::build(mesh, sources, std::vector<double>{1.0, 0.25});
    ASSERT_TRUE(sys);
    const std::vector<Vector2d> targets{s + Vector2d(10, 0), s + Vector2d(0, 10)};
    const auto warped = sys->solve(targets);
    ASSERT_TRUE(warped);
    EXPECT_LT((warpPoint(mesh, *warped, s) - (s + Vector2d(8, 2))).norm(), 1e-6);
}

TEST(WarpSystem, RefusesHugeMeshes) {
    const WarpMesh mesh = squareMesh(0, 0, 400, 10);  // 41 x 41 vertices
    const auto sys = WarpSystem::build(mesh, {});
    ASSERT_FALSE(sys);
    EXPECT_NE(sys.error().message.find("vertices"), std::string::npos);
}

TEST(WarpSystem, FactoredSolveEqualsDenseOperator) {
    const WarpMesh mesh = squareMesh(0, 0, 20, 10);
    const auto sources = randomPixels(mesh.box, 15, 3);
    std::vector<double> weights(sources.size(), 1.0);
    for (std::size_t k = 0; k < weights.size(); k += 3) weights[k] = 0.25;  // "synthetic"
    const auto sys = WarpSystem::build(mesh, sources, weights);
    ASSERT_TRUE(sys);
    std::mt19937 rng(9);
    std::normal_distribution<double> jitter(0, 2);
    std::vector<Vector2d> targets;
    Eigen::VectorXd p(2 * Eigen::Index(sources.size()));
    for (std::size_t k = 0; k < sources.size(); ++k) {
        targets.push_back(sources[k] * 1.1 + Vector2d(3 + jitter(rng), -2 + jitter(rng)));
        p.segment<2>(2 * Eigen::Index(k)) = targets.back();
    }
    const auto warped = sys->solve(targets);
    ASSERT_TRUE(warped);
    const Eigen::MatrixXd m = sys->denseOperator();
    ASSERT_EQ(m.rows(), 2 * Eigen::Index(mesh.vertices.size()));
    ASSERT_EQ(m.cols(), 2 * Eigen::Index(sources.size()));
    const Eigen::VectorXd viaDense = m * p + sys->denseOffset();
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        EXPECT_LT(((*warped)[v] - viaDense.segment<2>(2 * Eigen::Index(v))).norm(), 1e-9);
    EXPECT_FALSE(sys->solve(std::span(targets).first(3)));
}

TEST(WarpSystem, SnapsOutsideSamplesAndRejectsBadInput) {
    auto inL = [](int x, int y) { return x < 10 || y >= 20; };
    const auto mesh = buildWarpMesh(inL, 0, 0, 29, 29, 10);
    ASSERT_TRUE(mesh);
    const MeshLocation loc = locateInMesh(*mesh, Vector2d(25, 5));  // in the dropped cell
    EXPECT_TRUE(loc.snapped);
    EXPECT_NEAR(loc.barycentric.sum(), 1, 1e-12);
    EXPECT_GE(loc.barycentric.minCoeff(), 0);
    EXPECT_FALSE(locateInMesh(*mesh, Vector2d(5, 5)).snapped);

    const std::vector<Vector2d> one{Vector2d(5, 5)};
    const std::vector<Vector2d> bad{Vector2d(NAN, 5)};
    EXPECT_FALSE(WarpSystem::build(*mesh, bad));
    EXPECT_FALSE(WarpSystem::build(*mesh, one, std::vector<double>{0.0}));
    EXPECT_FALSE(WarpSystem::build(*mesh, one, std::vector<double>{1.0, 2.0}));
    EXPECT_FALSE(WarpSystem::build(WarpMesh{}, one));
    const std::vector<Vector3d> behind{Vector3d(0, 0, -1)};
    EXPECT_FALSE(medianDepth(Camera(), behind));
}
