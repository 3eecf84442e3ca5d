#include "TestCameras.h"
#include "tessera/ibr/ViewCoverage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tessera::ibr;
using Eigen::Vector3d;

namespace {

// A view of the plane z = 10 from (x, 0, 0), looking along +z.
Camera viewAt(double x) { return test::lookAt(Vector3d(x, 0, 0), Vector3d(x, 0, 10)); }

// Its footprint: superpixels every 20 px over the whole image, all at depth 10.
ViewFootprint footprintOfPlane() {
    std::vector<Eigen::Vector2f> centres;
    std::vector<float> depths;
    for (int v = 10; v < 480; v += 20)
        for (int u = 10; u < 640; u += 20) {
            centres.emplace_back(float(u), float(v));
            depths.push_back(10.0f);
        }
    return viewFootprint(viewAt(0), centres, depths);
}

// selectCovering's view of per-candidate cells.
std::vector<std::span<const char>> spans(const std::vector<std::vector<char>>& cells) {
    return {cells.begin(), cells.end()};
}

size_t count(const std::vector<char>& cells) {
    return size_t(std::count(cells.begin(), cells.end(), char(1)));
}

}  // namespace

TEST(ViewCoverage, FootprintIsTheMedianDepthPerCell) {
    const Camera view = viewAt(0);
    // The top-left cell (40 x 40 px) holds three superpixels with depth and one without; one
    // superpixel lies off the image.
    const std::vector<Eigen::Vector2f> centres = {{5, 5}, {30, 20}, {39, 39}, {20, 20}, {-5, 5}};
    const std::vector<float> depths = {10, 30, 12, 0, 10};
    const ViewFootprint f = viewFootprint(view, centres, depths);
    EXPECT_FLOAT_EQ(f[0], 12.0f);
    EXPECT_EQ(std::count_if(f.begin(), f.end(), [](float d) { return std::isfinite(d); }), 1);
    // A view with superpixels everywhere tiles its own image: every cell of every grid.
    const ViewFootprint full = footprintOfPlane();
    EXPECT_TRUE(std::all_of(full.begin(), full.end(), [](float d) { return d == 10.0f; }));
    EXPECT_EQ(count(coveredCells(view, view, full)), 32u * 24u);
}

TEST(ViewCoverage, CellsTheFootprintOverlapsInFront) {
    const Camera novel = viewAt(0);
    CoverageOptions grid;
    grid.gridWidth = 8;
    grid.gridHeight = 6;
    // A view 6.4 to the left (the novel image's half width at depth 10) draws its left half.
    const auto left = coveredCells(novel, viewAt(-6.4), footprintOfPlane(), grid);
    ASSERT_EQ(left.size(), 48u);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 8; ++c) EXPECT_EQ(left[size_t(r * 8 + c)], c < 4 ? 1 : 0) << r << "," << c;
    // Behind the camera, or off the image: nothing.
    const Camera away = test::lookAt(Vector3d(0, 0, 20), Vector3d(0, 0, 30));
    EXPECT_EQ(count(coveredCells(away, viewAt(0), footprintOfPlane(), grid)), 0u);
    EXPECT_EQ(count(coveredCells(novel, viewAt(40), footprintOfPlane(), grid)), 0u);
}

TEST(ViewCoverage, AFartherViewThatCoversTheRestBeatsANearerOneThatRepeats) {
    const Camera novel = viewAt(0);
    CoverageOptions options;
    options.viewsPerCell = 1;
    // Candidates best first: 0 and 1 draw the left half, 2 (a little farther) the right half.
    const std::vector<double> scores = {0.5, 0.6, 0.8};
    const ViewFootprint plane = footprintOfPlane();
    const std::vector<std::vector<char>> cells = {coveredCells(novel, viewAt(-6.4), plane, options),
                                                  coveredCells(novel, viewAt(-6.4), plane, options),
                                                  coveredCells(novel, viewAt(6.4), plane, options)};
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
    // Cameras without a size, and a hostile package's depths: nothing, no crash.
    const Camera empty;
    EXPECT_EQ(count(coveredCells(empty, viewAt(0), footprintOfPlane())), 0u);
    EXPECT_EQ(count(coveredCells(viewAt(0), empty, footprintOfPlane())), 0u);
    const ViewFootprint none = viewFootprint(empty, {}, {});
    EXPECT_TRUE(std::none_of(none.begin(), none.end(), [](float d) { return std::isfinite(d); }));
    ViewFootprint wild = footprintOfPlane();
    wild[0] = 1e38f;
    wild[1] = INFINITY;
    wild[2] = -1;
    wild[3] = NAN;
    wild[4] = 1e-30f;
    const auto cellsWild = coveredCells(viewAt(0), viewAt(0), wild);
    EXPECT_EQ(cellsWild.size(), 32u * 24u);
}
