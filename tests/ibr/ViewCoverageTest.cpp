#include "TestCameras.h"
#include "tessera/ibr/ViewCoverage.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace tessera::ibr;
using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {

// Points on the plane z = 10, x in [x0, x1], y in [-4, 4]: what a view of that strip draws.
std::vector<Vector3f> strip(float x0, float x1) {
    std::vector<Vector3f> p;
    for (float x = x0; x <= x1; x += 0.1f)
        for (float y = -4; y <= 4; y += 0.1f) p.emplace_back(x, y, 10.0f);
    return p;
}

// selectCovering's view of per-candidate cells.
std::vector<std::span<const char>> spans(const std::vector<std::vector<char>>& cells) {
    return {cells.begin(), cells.end()};
}

size_t count(const std::vector<char>& cells) {
    return size_t(std::count(cells.begin(), cells.end(), char(1)));
}

}  // namespace

TEST(ViewCoverage, CellsWherePointsLandInFront) {
    const Camera novel = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 10));
    CoverageOptions grid;
    grid.gridWidth = 8;
    grid.gridHeight = 6;
    // The left half of the image (x < 0 on the plane is u < cx).
    const auto left = coveredCells(novel, strip(-20, -0.05f), grid);
    ASSERT_EQ(left.size(), 48u);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 8; ++c) EXPECT_EQ(left[size_t(r * 8 + c)], c < 4 ? 1 : 0) << r << "," << c;
    // Behind the camera, off the image or not finite: nothing.
    std::vector<Vector3f> away = {{0, 0, -10}, {1000, 0, 10}, {NAN, 0, 10}};
    EXPECT_EQ(count(coveredCells(novel, away, grid)), 0u);
}

TEST(ViewCoverage, AFartherViewThatCoversTheRestBeatsANearerOneThatRepeats) {
    const Camera novel = test::lookAt(Vector3d(0, 0, 0), Vector3d(0, 0, 10));
    CoverageOptions options;
    options.viewsPerCell = 1;
    // Candidates best first: 0 and 1 draw the left half, 2 (a little farther) the right half.
    const std::vector<double> scores = {0.5, 0.6, 0.8};
    const std::vector<std::vector<char>> cells = {coveredCells(novel, strip(-20, 0), options),
                                                  coveredCells(novel, strip(-20, 0), options),
                                                  coveredCells(novel, strip(0, 20), options)};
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
    EXPECT_EQ(count(coveredCells(empty, strip(-1, 1))), 0u);
}
