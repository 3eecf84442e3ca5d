#pragma once
// Coverage in the frame's view choice. The nearest views (selectViews) of a camera past the
// end of a capture, or turned towards its edge, all see the same part of the scene and leave
// the rest of the image to the hole fill, while a slightly farther view would draw it. So the
// frame's views are picked greedily from the nearest candidates: each next one the candidate
// with the best score less what it adds to the image's coverage, counted on a coarse grid of
// the novel image from each view's footprint (what it draws, coarsely: its image in cells,
// each cell at the median depth of the superpixels centred in it).

#include "tessera/ibr/Camera.h"

#include <Eigen/Core>

#include <array>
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

// Cells of a view's image its footprint is made of, along each side.
inline constexpr int kFootprintCellsX = 16, kFootprintCellsY = 12;

// A view's footprint: per cell of a kFootprintCellsX x kFootprintCellsY grid over its image
// (row-major), the median depth (camera z) of the superpixels centred in it, NaN where none
// with depth is. 768 bytes a view, so a walk through any number of views keeps them all.
using ViewFootprint = std::array<float, kFootprintCellsX * kFootprintCellsY>;

// The footprint of `view` from its superpixels' centre pixels and depths (those without a
// positive, finite depth are left out).
ViewFootprint viewFootprint(const Camera& view, std::span<const Eigen::Vector2f> centres,
                            std::span<const float> depths);

// The grid cells of `novel` that `view`'s footprint overlaps (each footprint cell, its
// corners at its depth, as its bounding box in the novel image; cells with a corner behind
// the novel camera are left out), one flag per cell, row-major, gridWidth x gridHeight, into
// `cells` (resized; it keeps its capacity).
void coveredCells(const Camera& novel, const Camera& view, const ViewFootprint& footprint,
                  const CoverageOptions& options, std::vector<char>& cells);
std::vector<char> coveredCells(const Camera& novel, const Camera& view,
                               const ViewFootprint& footprint, const CoverageOptions& options = {});

// Indices into the candidates (given best first, with their viewScore in `scores`; `cells[i]`
// candidate i's coveredCells) of up to `count` views, picked one at a time: each time the
// one with the least score - weight * gain, where gain is the fraction of the grid's cells that
// it draws into and fewer than viewsPerCell chosen views cover yet. Ties go to the better-ranked
// candidate, so the result is deterministic; with weight 0 it is the first `count` candidates.
std::vector<int> selectCovering(std::span<const double> scores,
                                std::span<const std::span<const char>> cells, int count,
                                const CoverageOptions& options = {});

}  // namespace tessera::ibr
