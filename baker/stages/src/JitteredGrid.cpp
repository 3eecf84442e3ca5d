#include "JitteredGrid.h"

#include "stages/Superpixels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace tessera::baker {

namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

double unit(std::uint64_t h) {
    return static_cast<double>(h >> 11) * 0x1.0p-53;
}

struct Cell {
    int x = -1, y = -1;
    double distance = std::numeric_limits<double>::infinity();
};

// One pass over the bounding box with square cells of edge `step`.
std::vector<Cell> fillCells(const cv::Mat& labels, const Superpixel& sp, int id, double step) {
    const int w = sp.x1 - sp.x0, h = sp.y1 - sp.y0;
    const int cols = std::max(1, static_cast<int>(std::ceil(w / step)));
    const int rows = std::max(1, static_cast<int>(std::ceil(h / step)));
    std::vector<Cell> cells(static_cast<size_t>(cols) * static_cast<size_t>(rows));
    // Jitter only partly (70 % of the cell) so neighbouring picks keep some spacing.
    constexpr double kJitter = 0.7;
    std::vector<Eigen::Vector2d> aim(cells.size());
    for (size_t c = 0; c < cells.size(); ++c) {
        const std::uint64_t hx = mix((static_cast<std::uint64_t>(id) << 32) ^ (2 * c));
        const std::uint64_t hy = mix((static_cast<std::uint64_t>(id) << 32) ^ (2 * c + 1));
        const double cx = static_cast<double>(c % static_cast<size_t>(cols));
        const double cy = static_cast<double>(c / static_cast<size_t>(cols));
        aim[c] = Eigen::Vector2d(sp.x0 + (cx + 0.5 + kJitter * (unit(hx) - 0.5)) * step,
                                 sp.y0 + (cy + 0.5 + kJitter * (unit(hy) - 0.5)) * step);
    }
    for (int y = sp.y0; y < sp.y1; ++y) {
        const int* row = labels.ptr<int>(y);
        const int cy = std::min(rows - 1, static_cast<int>((y - sp.y0) / step));
        for (int x = sp.x0; x < sp.x1; ++x) {
            if (row[x] != id) continue;
            const int cx = std::min(cols - 1, static_cast<int>((x - sp.x0) / step));
            const size_t c =
                static_cast<size_t>(cy) * static_cast<size_t>(cols) + static_cast<size_t>(cx);
            const double d = (Eigen::Vector2d(x + 0.5, y + 0.5) - aim[c]).squaredNorm();
            if (d < cells[c].distance) cells[c] = Cell{x, y, d};  // ties keep raster order
        }
    }
    return cells;
}

}  // namespace

std::vector<Eigen::Vector2d> jitteredGridPositions(const cv::Mat& labels, const Superpixel& sp,
                                                   int id, int wanted) {
    wanted = std::min(wanted, sp.pixelCount);
    std::vector<Eigen::Vector2d> out;
    if (wanted <= 0) return out;
    double step = std::sqrt(static_cast<double>(sp.pixelCount) / wanted);
    for (;;) {
        std::vector<Cell> cells = fillCells(labels, sp, id, step);
        out.clear();
        for (const Cell& c : cells)
            if (c.x >= 0) out.emplace_back(c.x + 0.5, c.y + 0.5);
        // With unit cells every mask pixel is its own cell, so the loop ends there.
        if (static_cast<int>(out.size()) >= wanted || step <= 1.0) return out;
        step = std::max(1.0, step * 0.85);
    }
}

}  // namespace tessera::baker
