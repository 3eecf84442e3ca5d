// MESH's depth grid (ibr/DepthMesh.h): planes come back exactly, curved surfaces far better
// than one plane, and depthAt is the surface the two triangles of each cell draw.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <random>

#include "TestCameras.h"
#include "tessera/ibr/DepthMesh.h"
#include "tessera/ibr/Plane.h"

using namespace tessera::ibr;

namespace {

struct Samples {
    std::vector<Eigen::Vector2d> pixels;
    std::vector<double> depths;
};

// Samples at random pixels of the box [x0, x0 + w) x [y0, y0 + h) of depth(pixel).
template <class Depth>
Samples sampleBox(int x0, int y0, int w, int h, int count, Depth depth, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(x0, x0 + w), uy(y0, y0 + h);
    Samples s;
    for (int k = 0; k < count; ++k) {
        const Eigen::Vector2d p(ux(rng), uy(rng));
        s.pixels.push_back(p);
        s.depths.push_back(depth(p));
    }
    return s;
}

DepthGridOptions sixPixelCells() {
    DepthGridOptions options;
    options.cellSize = 6;
    return options;
}

}  // namespace

TEST(DepthMesh, APlaneComesBackExactly) {
    // A slanted plane: inverse depth affine in the pixel coordinates.
    auto depth = [](const Eigen::Vector2d& p) { return 1.0 / (0.2 + 0.0004 * p.x() - 0.0003 * p.y()); };
    const Samples s = sampleBox(300, 200, 30, 26, 40, depth);
    DepthGridOptions options;
    options.cellSize = 6;
    auto grid = fitDepthGrid(300, 200, 330, 226, s.pixels, s.depths, options);
    ASSERT_TRUE(grid.has_value());
    EXPECT_EQ(grid->cols, 5);
    EXPECT_EQ(grid->rows, 5);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(300, 330), uy(200, 226);
    for (int k = 0; k < 200; ++k) {
        const Eigen::Vector2d p(ux(rng), uy(rng));
        EXPECT_NEAR(depthAt(*grid, p) / depth(p), 1.0, 1e-6) << p.transpose();
    }
}

TEST(DepthMesh, ACurvedSurfaceIsFollowedWhereOnePlaneCannot) {
    // A bump: depth 5 at the edges of the box, 4.7 at its centre.
    auto depth = [](const Eigen::Vector2d& p) {
        const double r2 = ((p - Eigen::Vector2d(315, 215)) / 15.0).squaredNorm();
        return 5.0 - 0.3 * std::exp(-r2);
    };
    const Samples s = sampleBox(300, 200, 30, 30, 120, depth);
    auto grid = fitDepthGrid(300, 200, 330, 230, s.pixels, s.depths, sixPixelCells());
    ASSERT_TRUE(grid.has_value());
    // The best plane in the least-squares sense, for comparison.
    Eigen::MatrixXd a(static_cast<Eigen::Index>(s.pixels.size()), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(s.pixels.size()));
    for (size_t k = 0; k < s.pixels.size(); ++k) {
        a.row(static_cast<Eigen::Index>(k)) << 1, s.pixels[k].x(), s.pixels[k].y();
        b(static_cast<Eigen::Index>(k)) = s.depths[k];
    }
    const Eigen::Vector3d plane = a.colPivHouseholderQr().solve(b);
    // RMS depth error over the box's pixels.
    double meshError = 0, planeError = 0;
    int n = 0;
    for (int y = 200; y < 230; ++y)
        for (int x = 300; x < 330; ++x, ++n) {
            const Eigen::Vector2d p(x + 0.5, y + 0.5);
            meshError += std::pow(depthAt(*grid, p) - depth(p), 2);
            planeError += std::pow(plane.dot(Eigen::Vector3d(1, p.x(), p.y())) - depth(p), 2);
        }
    meshError = std::sqrt(meshError / n), planeError = std::sqrt(planeError / n);
    std::printf("RMS depth error: mesh %.4f, best plane %.4f\n", meshError, planeError);
    // The mesh follows the curved surface that no one plane can: well under half the error.
    EXPECT_LT(meshError, 0.4 * planeError) << "mesh " << meshError << ", plane " << planeError;
}

TEST(DepthMesh, DepthAtIsTheDrawnTriangles) {
    const Camera camera = test::lookAt({0, 0, -5}, {0, 0, 0});
    auto depth = [](const Eigen::Vector2d& p) { return 4.0 + 0.02 * std::sin(p.x()) + 0.001 * p.y(); };
    const Samples s = sampleBox(100, 100, 24, 24, 60, depth);
    auto grid = fitDepthGrid(100, 100, 124, 124, s.pixels, s.depths, sixPixelCells());
    ASSERT_TRUE(grid.has_value());
    auto world = [&](int c, int r) { return camera.unproject(grid->vertexPixel(c, r), grid->at(c, r)); };
    for (int r = 0; r < grid->rows; ++r)
        for (int c = 0; c < grid->cols; ++c) {
            // At the vertices: their depth.
            EXPECT_NEAR(depthAt(*grid, grid->vertexPixel(c, r)), grid->at(c, r), 1e-9);
            // Inside each triangle: on the plane through its three 3D vertices.
            const std::array<std::array<Eigen::Vector3d, 3>, 2> tris{
                {{world(c, r), world(c + 1, r), world(c + 1, r + 1)},
                 {world(c, r), world(c + 1, r + 1), world(c, r + 1)}}};
            const std::array<Eigen::Vector2d, 2> inside{
                grid->vertexPixel(c, r) + grid->cellSize * Eigen::Vector2d(0.7, 0.2),
                grid->vertexPixel(c, r) + grid->cellSize * Eigen::Vector2d(0.2, 0.7)};
            for (size_t t = 0; t < 2; ++t) {
                const Eigen::Vector3d n = (tris[t][1] - tris[t][0]).cross(tris[t][2] - tris[t][0]).normalized();
                const Eigen::Vector3d x = pointAt(camera, *grid, inside[t]);
                EXPECT_NEAR(n.dot(x - tris[t][0]), 0.0, 1e-9) << "cell " << c << "," << r << " triangle " << t;
            }
        }
}

TEST(DepthMesh, TooFewOrBadSamplesGiveNoGridAndDegenerateOnesStayFinite) {
    DepthGridOptions options;
    const Samples few = sampleBox(0, 0, 20, 20, options.minSamples - 1, [](const Eigen::Vector2d&) { return 3.0; });
    EXPECT_FALSE(fitDepthGrid(0, 0, 20, 20, few.pixels, few.depths, options).has_value());
    Samples bad = sampleBox(0, 0, 20, 20, 20, [](const Eigen::Vector2d&) { return 3.0; });
    bad.depths[4] = std::nan("");
    EXPECT_FALSE(fitDepthGrid(0, 0, 20, 20, bad.pixels, bad.depths, options).has_value());
    bad.depths[4] = -1;
    EXPECT_FALSE(fitDepthGrid(0, 0, 20, 20, bad.pixels, bad.depths, options).has_value());
    // All samples on one line: no plane can be fitted, the weighted mean still gives depth.
    Samples line;
    for (int k = 0; k < 12; ++k) {
        line.pixels.emplace_back(2.0 + k, 5.0);
        line.depths.push_back(3.0 + 0.001 * k);
    }
    auto grid = fitDepthGrid(0, 0, 20, 20, line.pixels, line.depths, options);
    ASSERT_TRUE(grid.has_value());
    for (double z : grid->depth) {
        EXPECT_GE(z, 3.0 / options.depthClampRatio - 1e-6);
        EXPECT_LE(z, 3.011 * options.depthClampRatio + 1e-6);
    }
}

TEST(DepthMesh, OutliersAreIgnoredAndADepthEdgeGivesNoGrid) {
    DepthGridOptions options;
    // A fronto-parallel wall at depth 4 with two stereo outliers at depth 2.
    Samples wall = sampleBox(0, 0, 24, 24, 60, [](const Eigen::Vector2d&) { return 4.0; });
    wall.depths[10] = wall.depths[30] = 2.0;
    auto grid = fitDepthGrid(0, 0, 24, 24, wall.pixels, wall.depths, options);
    ASSERT_TRUE(grid.has_value());
    for (double z : grid->depth) EXPECT_NEAR(z, 4.0, 1e-5);
    // Half the superpixel at depth 4, half at 8: a rubber sheet over the edge would streak.
    Samples edge = sampleBox(0, 0, 24, 24, 80, [](const Eigen::Vector2d& p) { return p.x() < 12 ? 4.0 : 8.0; });
    EXPECT_FALSE(fitDepthGrid(0, 0, 24, 24, edge.pixels, edge.depths, options).has_value());
}
