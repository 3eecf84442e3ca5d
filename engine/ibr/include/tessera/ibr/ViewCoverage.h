#pragma once
// Coverage in the frame's view choice. The nearest views (selectViews) of a camera past the
// end of a capture, or turned towards its edge, all see the same part of the scene and leave
// the rest of the image to the hole fill, while a slightly farther view would draw it. So the
// frame's views are picked greedily from the nearest candidates: each next one the candidate
// with the best score less what it adds to the image's coverage, measured on a coarse grid of
// the novel image from sample points of what each view draws (its superpixels' centres).

#include "tessera/ibr/Camera.h"

#include <Eigen/Core>

#include <functional>
#include <span>
#include <vector>

namespace tessera::ibr {

struct CoverageOptions {
    // Cells of the novel image the coverage is counted on.
    int gridWidth = 32, gridHeight = 24;
    // A cell is covered once this many chosen views draw into it: the blend mixes 2 views.
    int viewsPerCell = 2;
    // Score units (viewScore) that covering the whole image once is worth; 0: the nearest
    // views, as selectViews.
    double weight = 1.0;
};

// The grid cells of `novel` that `points` (world) land in, in front of it: one flag per cell,
// row-major, gridWidth x gridHeight.
std::vector<char> coveredCells(const Camera& novel, std::span<const Eigen::Vector3f> points,
                               const CoverageOptions& options = {});
// The same into `cells` (resized), which keeps its capacity from frame to frame.
void coveredCells(const Camera& novel, std::span<const Eigen::Vector3f> points,
                  const CoverageOptions& options, std::vector<char>& cells);

// Indices into the candidates (given best first, with their viewScore in `scores`; `cells[i]`
// candidate i's coveredCells) of up to `count` views, picked one at a time: each time the
// one with the least score - weight * gain, where gain is the fraction of the grid's cells that
// it draws into and fewer than viewsPerCell chosen views cover yet. Ties go to the better-ranked
// candidate, so the result is deterministic; with weight 0 it is the first `count` candidates.
std::vector<int> selectCovering(std::span<const double> scores,
                                std::span<const std::span<const char>> cells, int count,
                                const CoverageOptions& options = {});

}  // namespace tessera::ibr
