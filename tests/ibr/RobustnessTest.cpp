// Garbage in, no crash out: random and non-finite inputs to every entry point that may see
// untrusted data (a corrupt package, a bad reconstruction).
#include "TestCameras.h"
#include "tessera/ibr/BlendWeights.h"
#include "tessera/ibr/Plane.h"
#include "tessera/ibr/Quad.h"
#include "tessera/ibr/ViewSelection.h"
#include "tessera/ibr/Warp.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

using namespace tessera::ibr;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

double wild(std::mt19937& rng) {
    static const double special[] = {0.0,
                                     -0.0,
                                     1e300,
                                     -1e300,
                                     1e-300,
                                     std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::quiet_NaN()};
    std::uniform_real_distribution<double> u(-10, 10);
    return rng() % 8 == 0 ? special[rng() % 7] : u(rng);
}

}  // namespace

TEST(Robustness, RandomInputsNeverCrash) {
    std::mt19937 rng(42);
    const Camera cam = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 5));
    int planes = 0, meshes = 0, systems = 0;
    for (int round = 0; round < 200; ++round) {
        std::vector<Vector3d> pts(rng() % 12);
        for (auto& p : pts) p = Vector3d(wild(rng), wild(rng), wild(rng));
        planes += fitPlaneRansac(cam, pts).ok();
        (void)fitPlaneLeastSquares(pts);
        const Plane plane{Vector3d(wild(rng), wild(rng), wild(rng)).normalized(), wild(rng)};
        const PixelBox box{wild(rng), wild(rng), wild(rng), wild(rng)};
        (void)backProjectBox(cam, box, plane);
        (void)backProjectBoxFronto(cam, box, wild(rng));
        (void)planeHomography(cam, cam, plane);
        (void)isGrazing(plane, cam, box.centre());
        (void)medianDepth(cam, pts);

        const int w = int(rng() % 40) - 2, h = int(rng() % 40) - 2;
        std::vector<std::uint8_t> mask(std::size_t(std::max(0, w) * std::max(0, h)));
        for (auto& m : mask) m = rng() % 3 == 0;
        const double cell = wild(rng);
        auto mesh = buildWarpMesh(mask, 5, 7, 5 + w - 1, 7 + h - 1, cell);
        if (!mesh) continue;
        ++meshes;
        std::vector<Vector2d> src(rng() % 6);
        for (auto& s : src) s = Vector2d(wild(rng), wild(rng));
        (void)locateInMesh(*mesh, Vector2d(1e6, -1e6));
        (void)locateInMesh(*mesh, Vector2d(1e300, std::numeric_limits<double>::quiet_NaN()));
        (void)warpPoint(*mesh, mesh->vertices, Vector2d(-1e300, 1e300));
        WarpMesh broken = *mesh;
        broken.triangles.back()[1] = std::uint32_t(broken.vertices.size());
        EXPECT_FALSE(validateWarpMesh(broken));
        EXPECT_FALSE(WarpSystem::build(broken, {}));
        broken = *mesh;
        broken.cellTriangle.pop_back();
        EXPECT_FALSE(validateWarpMesh(broken));
        auto sys = WarpSystem::build(*mesh, src);
        if (!sys) continue;
        ++systems;
        std::vector<Vector2d> dst(src.size());
        for (auto& d : dst) d = Vector2d(wild(rng), wild(rng));
        (void)sys->solve(dst);
    }
    // The generator reaches the interesting paths, not just the first rejection.
    EXPECT_GT(meshes, 10);
    EXPECT_GT(systems, 3);

    std::vector<ViewPose> views(6);
    for (auto& v : views)
        v = {Vector3d(wild(rng), wild(rng), wild(rng)), Vector3d(wild(rng), wild(rng), wild(rng))};
    for (int i : selectViews(views[0], views)) {
        EXPECT_GE(i, 0);
        EXPECT_LT(i, 6);
    }
    (void)planes;
}
