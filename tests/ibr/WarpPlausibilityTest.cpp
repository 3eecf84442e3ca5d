#include "TestCameras.h"
#include "tessera/ibr/Warp.h"
#include "tessera/ibr/WarpPlausibility.h"

#include <gtest/gtest.h>

using namespace tessera::ibr;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

WarpMesh square() {
    auto mesh = buildWarpMesh([](int, int) { return true; }, 0, 0, 39, 39, 10);
    EXPECT_TRUE(mesh);
    return *mesh;
}

std::vector<Vector2d> similarity(const std::vector<Vector2d>& v, double scale, double angle,
                                 Vector2d shift) {
    const Eigen::Rotation2Dd r(angle);
    std::vector<Vector2d> out;
    for (const auto& p : v) out.push_back(scale * (r * p) + shift);
    return out;
}

}  // namespace

TEST(WarpPlausibility, SimilaritiesWithinTheAreaBoundPass) {
    const WarpMesh m = square();
    const auto fronto = similarity(m.vertices, 1.0, 0.0, {5, 3});
    EXPECT_TRUE(warpIsPlausible(m.triangles, fronto, fronto));
    // The default bound is 1.5 in area, 1.2247 in scale: just inside passes, just outside fails.
    EXPECT_TRUE(warpIsPlausible(m.triangles, similarity(m.vertices, 1.22, 0.3, {}), fronto));
    EXPECT_FALSE(warpIsPlausible(m.triangles, similarity(m.vertices, 1.23, 0.3, {}), fronto));
    EXPECT_TRUE(warpIsPlausible(m.triangles, similarity(m.vertices, 0.82, -0.2, {}), fronto));
    EXPECT_FALSE(warpIsPlausible(m.triangles, similarity(m.vertices, 0.81, -0.2, {}), fronto));
    WarpPlausibilityOptions loose;
    loose.maxTriangleAreaRatio = 4;
    EXPECT_TRUE(warpIsPlausible(m.triangles, similarity(m.vertices, 1.9, 0, {}), fronto, loose));
}

TEST(WarpPlausibility, ATornMeshFailsThoughItsTotalAreaHardlyChanges) {
    // A superpixel straddling a silhouette: the vertices of one column follow the far
    // surface, the rest the near one. The cells between them stretch to 4x their width
    // while the mesh as a whole grows by under 2x, which a bound on the total area passed.
    const WarpMesh m = square();  // 5 x 5 vertices 10 pixels apart
    auto torn = m.vertices;
    for (auto& p : torn)
        if (p.x() < 5) p.x() -= 30;
    EXPECT_FALSE(warpIsPlausible(m.triangles, torn, m.vertices));
    // Bending it gently (a few percent per cell) is what warps are for.
    auto bent = m.vertices;
    for (auto& p : bent) p.x() += 0.002 * p.x() * p.x();
    EXPECT_TRUE(warpIsPlausible(m.triangles, bent, m.vertices));
}

TEST(WarpPlausibility, AStretchedMeshFails) {
    // The failure it exists for: conflicting sample depths pull one side of the mesh far
    // away; the mesh stays unflipped but its area grows by much more than any depth would.
    const WarpMesh m = square();
    auto stretched = m.vertices;
    for (auto& p : stretched) p.x() *= 3.0;
    EXPECT_FALSE(warpIsPlausible(m.triangles, stretched, m.vertices));
}

TEST(WarpPlausibility, AFlippedTriangleFails) {
    const WarpMesh m = square();
    auto folded = m.vertices;
    // Move one inner vertex across its neighbours: the triangles around it flip while the
    // total area hardly changes.
    const size_t inner = 1 * 5 + 1;  // 5 x 5 vertices, row-major
    ASSERT_LT(inner, folded.size());
    folded[inner] += Vector2d(22, 22);
    EXPECT_FALSE(warpIsPlausible(m.triangles, folded, m.vertices));
}

TEST(WarpPlausibility, BadInputIsImplausible) {
    const WarpMesh m = square();
    EXPECT_FALSE(warpIsPlausible({}, m.vertices, m.vertices));
    std::vector<Vector2d> shorter(m.vertices.begin(), m.vertices.end() - 1);
    EXPECT_FALSE(warpIsPlausible(m.triangles, shorter, m.vertices));
    auto nan = m.vertices;
    nan[0].x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(warpIsPlausible(m.triangles, nan, m.vertices));
    std::vector<Vector2d> point(m.vertices.size(), Vector2d(1, 1));  // zero reference areas
    EXPECT_FALSE(warpIsPlausible(m.triangles, m.vertices, point));
    std::vector<std::array<uint32_t, 3>> outOfRange{{0, 1, 9999}};
    EXPECT_FALSE(warpIsPlausible(outOfRange, m.vertices, m.vertices));
}

TEST(WarpPlausibility, FrontoParallelMeshIsThePlaneSeenFromTheTarget) {
    // A source camera looking down +z and a target one unit to its right: at depth 5 every
    // vertex moves left by fx * 1 / 5 = 100 pixels, nothing else.
    const Camera source = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const Camera target = test::lookAt(Vector3d(1, 0, 0), Vector3d(1, 0, 5));
    const WarpMesh m = square();
    const auto fronto = frontoParallelMesh(m.vertices, source, 5.0, target);
    ASSERT_EQ(fronto.size(), m.vertices.size());
    for (size_t i = 0; i < fronto.size(); ++i)
        EXPECT_LT((fronto[i] - (m.vertices[i] - Vector2d(100, 0))).norm(), 1e-9) << i;
    // A target that looks away sees none of it.
    const Camera away = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, -5));
    EXPECT_TRUE(frontoParallelMesh(m.vertices, source, 5.0, away).empty());
}

TEST(WarpPlausibility, PlausibleWarpKeepsAGoodWarpAndReplacesATornOne) {
    const Camera source = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    const Camera target = test::lookAt(Vector3d(1, 0, 0), Vector3d(1, 0, 5));
    const WarpMesh m = square();
    const auto fronto = frontoParallelMesh(m.vertices, source, 5.0, target);
    // Slightly off the plane (a 5 % scale): plausible, drawn as solved.
    const auto good = similarity(fronto, 1.05, 0.0, {});
    EXPECT_EQ(plausibleWarp(m.triangles, m.vertices, source, 5.0, target, good), good);
    // Torn apart (3x wider): the fronto-parallel mesh is drawn.
    auto torn = fronto;
    for (auto& p : torn) p.x() *= 3.0;
    EXPECT_EQ(plausibleWarp(m.triangles, m.vertices, source, 5.0, target, torn), fronto);
    // No fronto-parallel mesh to fall back on (the target looks away): the warp stays.
    const Camera away = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, -5));
    EXPECT_EQ(plausibleWarp(m.triangles, m.vertices, source, 5.0, away, torn), torn);
}
