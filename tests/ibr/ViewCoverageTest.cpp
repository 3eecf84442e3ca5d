#include "TestCameras.h"
#include "tessera/ibr/ViewCoverage.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace tessera::ibr;
using Eigen::Vector3d;

namespace {

// The footprint of a view of the plane z = 10 seen from (x, 0, 0) looking along +z.
std::vector<FootprintQuad> footprintAt(double x) {
    const Camera view = test::lookAt(Vector3d(x, 0, 0), Vector3d(x, 0, 10));
    std::vector<Eigen::Vector2f> centres;
    std::vector<float> depths;
    for (int v = 10; v < 480; v += 20)
        for (int u = 10; u < 640; u += 20) {
            centres.emplace_back(float(u), float(v));
            depths.push_back(10.0f);
        }
    return viewFootprint(view, centres, depths);
}

// selectCovering's view of per-candidate cells.
std::vector<std::span<const char>> spans(const std::vector<std::vector<char>>& cells) {
    return {cells.begin(), cells.end()};
}

size_t count(const std::vector<char>& cells) {
    return size_t(std::count(cells.begin(), cells.end(), char(1)));
}

}  // namespace

TEST(ViewCoverage, FootprintTilesWhatTheViewDraws) {
    const Camera view = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 10));
    // One superpixel with depth in the top-left cell, one without, one off the image.
    const std::vector<Eigen::Vector2f> centres = {{5, 5}, {300, 200}, {-5, 5}};
    const std::vector<float> depths = {10, 0, 10};
    const auto quads = viewFootprint(view, centres, depths);
    ASSERT_EQ(quads.size(), 1u);
    // The top-left cell (40 x 40 px) at depth 10: x and y from -6.4 / -4.8 over 0.8.
    EXPECT_NEAR(quads[0][0].x(), -6.4f, 1e-4f);
    EXPECT_NEAR(quads[0][0].y(), -4.8f, 1e-4f);
    EXPECT_NEAR(quads[0][2].x(), -5.6f, 1e-4f);
    EXPECT_NEAR(quads[0][2].z(), 10.0f, 1e-4f);
    // A full view tiles its own image: every cell of every grid.
    EXPECT_EQ(footprintAt(0).size(), size_t(kFootprintCellsX * kFootprintCellsY));
    EXPECT_EQ(count(coveredCells(view, footprintAt(0))), 32u * 24u);
}

TEST(ViewCoverage, CellsTheFootprintOverlapsInFront) {
    const Camera novel = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 10));
    CoverageOptions grid;
    grid.gridWidth = 8;
    grid.gridHeight = 6;
    // A view 6.4 to the left (the novel image's half width at depth 10) draws its left half.
    const auto left = coveredCells(novel, footprintAt(-6.4), grid);
    ASSERT_EQ(left.size(), 48u);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 8; ++c) EXPECT_EQ(left[size_t(r * 8 + c)], c < 4 ? 1 : 0) << r << "," << c;
    // Behind the camera, or off the image: nothing.
    const Camera away = test::lookAt(Vector3d(0, 0, 20), Vector3d(0, 0, 30));
    EXPECT_EQ(count(coveredCells(away, footprintAt(0), grid)), 0u);
    EXPECT_EQ(count(coveredCells(novel, footprintAt(40), grid)), 0u);
}

TEST(ViewCoverage, AFartherViewThatCoversTheRestBeatsANearerOneThatRepeats) {
    const Camera novel = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 10));
    CoverageOptions options;
    options.viewsPerCell = 1;
    // Candidates best first: 0 and 1 draw the left half, 2 (a little farther) the right half.
    const std::vector<double> scores = {0.5, 0.6, 0.8};
    const std::vector<std::vector<char>> cells = {coveredCells(novel, footprintAt(-6.4), options),
                                                  coveredCells(novel, footprintAt(-6.4), options),
                                                  coveredCells(novel, footprintAt(6.4), options)};
    EXPECT_EQ(selectCovering(scores, spans(cells), 2, options), (std::vector<int>{0, 2}));
    // Weight 0 is the nearest views; a weight too small for half the image is, too.
    options.weight = 0;
    EXPECT_EQ(selectCovering(scores, spans(cells), 2, options), (std::vector<int>{0, 1}));
    options.weight = 0.3;  // half the image is worth 0.15 < 0.8 - 0.6
    EXPECT_EQ(selectCovering(scores, spans(cells), 2, options), (std::vector<int>{0, 1}));
    // Two views per cell (the blend mixes 2): the nearer repeat adds as much as the other half.
    options.weight = 2;
    options.viewsPerCell = 2;
    EXPECT_EQ(selectCovering(scores, spans(cells), 3, options), (std::vector<int>{0, 1, 2}));
}

TEST(ViewCoverage, DeterministicAndSafe) {
    const std::vector<double> scores = {1.0, 1.0, INFINITY};
    const std::vector<std::vector<char>> cells = {{1, 0}, {1, 0}, {1, 1}};
    // Ties go to the better-ranked candidate; a rejected (infinite) score is never chosen.
    EXPECT_EQ(selectCovering(scores, spans(cells), 3), (std::vector<int>{0, 1}));
    EXPECT_TRUE(selectCovering(scores, spans(cells), 0).empty());
    EXPECT_TRUE(selectCovering({}, {}, 4).empty());
    const Camera empty;
    EXPECT_EQ(count(coveredCells(empty, footprintAt(0))), 0u);
    // A hostile package's corners: none that do not project, all cells for a huge quad.
    const Camera novel = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 10));
    using V = Eigen::Vector3f;
    const std::vector<FootprintQuad> wild = {{V(1e30f, 0, 10), V(-1e30f, 0, 1), V(0, 0, INFINITY),
                                              V(NAN, 0, 10)}};
    EXPECT_EQ(count(coveredCells(novel, wild)), 0u);
    const std::vector<FootprintQuad> huge = {{V(-1e6f, -1e6f, 10), V(1e6f, -1e6f, 10),
                                              V(1e6f, 1e6f, 10), V(-1e6f, 1e6f, 10)}};
    EXPECT_EQ(count(coveredCells(novel, huge)), 32u * 24u);
    EXPECT_TRUE(viewFootprint(empty, {}, {}).empty());
}
