#include "tessera/ibr/ViewCoverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::ibr {

ViewFootprint viewFootprint(const Camera& view, std::span<const Eigen::Vector2f> centres,
                            std::span<const float> depths) {
    ViewFootprint footprint;
    footprint.fill(std::numeric_limits<float>::quiet_NaN());
    const int width = view.width(), height = view.height();
    if (width <= 0 || height <= 0) return footprint;
    const float cw = float(width) / kFootprintCellsX, ch = float(height) / kFootprintCellsY;
    std::vector<std::vector<float>> cellDepths(footprint.size());
    for (size_t i = 0; i < centres.size() && i < depths.size(); ++i) {
        const Eigen::Vector2f& p = centres[i];
        if (!(depths[i] > 0) || !std::isfinite(depths[i]) ||
            !(p.x() >= 0 && p.y() >= 0 && p.x() < float(width) && p.y() < float(height)))
            continue;
        const int cx = std::min(kFootprintCellsX - 1, int(p.x() / cw));
        const int cy = std::min(kFootprintCellsY - 1, int(p.y() / ch));
        cellDepths[size_t(cy) * kFootprintCellsX + size_t(cx)].push_back(depths[i]);
    }
    for (size_t c = 0; c < footprint.size(); ++c) {
        auto& d = cellDepths[c];
        if (d.empty()) continue;
        std::nth_element(d.begin(), d.begin() + ptrdiff_t(d.size() / 2), d.end());
        footprint[c] = d[d.size() / 2];
    }
    return footprint;
}

void coveredCells(const Camera& novel, const Camera& view, const ViewFootprint& footprint,
                  const CoverageOptions& options, std::vector<char>& cells) {
    const int gw = std::max(1, options.gridWidth), gh = std::max(1, options.gridHeight);
    cells.assign(size_t(gw) * size_t(gh), 0);
    const int width = novel.width(), height = novel.height();
    if (width <= 0 || height <= 0 || view.width() <= 0 || view.height() <= 0) return;
    // A view pixel p at depth z lies at z * a(p) + b in the novel camera's frame:
    // a(p) = R_novel R_view^T K_view^-1 (u, v, 1), b = R_novel C_view + t_novel.
    const Eigen::Matrix3d a = novel.rotation() * view.rotation().transpose() * view.Kinv();
    const Eigen::Vector3d b = novel.rotation() * view.centre() + novel.translation();
    constexpr int kCornersX = kFootprintCellsX + 1, kCornersY = kFootprintCellsY + 1;
    std::array<Eigen::Vector3d, kCornersX * kCornersY> rays;
    const double cw = double(view.width()) / kFootprintCellsX;
    const double ch = double(view.height()) / kFootprintCellsY;
    for (int y = 0; y < kCornersY; ++y)
        for (int x = 0; x < kCornersX; ++x)
            rays[size_t(y * kCornersX + x)] = a * Eigen::Vector3d(x * cw, y * ch, 1.0);
    const auto& k = novel.intrinsics();
    const double sx = double(gw) / width, sy = double(gh) / height;
    for (int cy = 0; cy < kFootprintCellsY; ++cy)
        for (int cx = 0; cx < kFootprintCellsX; ++cx) {
            const double z = footprint[size_t(cy * kFootprintCellsX + cx)];
            if (!(z > 0) || !std::isfinite(z)) continue;
            double u0 = INFINITY, v0 = INFINITY, u1 = -INFINITY, v1 = -INFINITY;
            bool inFront = true;
            for (int corner = 0; corner < 4 && inFront; ++corner) {
                const int x = cx + (corner == 1 || corner == 2), y = cy + (corner >= 2);
                const Eigen::Vector3d c = z * rays[size_t(y * kCornersX + x)] + b;
                const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
                // Behind the camera, or a hostile package's corners: no bounded projection.
                inFront = c.z() > 1e-9 && std::isfinite(u) && std::isfinite(v);
                u0 = std::min(u0, u);
                u1 = std::max(u1, u);
                v0 = std::min(v0, v);
                v1 = std::max(v1, v);
            }
            if (!inFront || !(u1 > 0 && v1 > 0 && u0 < width && v0 < height)) continue;
            // The cells the box [u0, u1) x [v0, v1) overlaps (a box ending on a cell's edge
            // does not reach into it), clamped before the conversion to int.
            constexpr double kEdge = 1e-6;
            const int c0 = int(std::floor(std::max(u0 * sx, 0.0)));
            const int c1 = std::min(gw - 1, int(std::ceil(std::min(u1 * sx, double(gw)) - kEdge)) - 1);
            const int r0 = int(std::floor(std::max(v0 * sy, 0.0)));
            const int r1 = std::min(gh - 1, int(std::ceil(std::min(v1 * sy, double(gh)) - kEdge)) - 1);
            for (int row = r0; row <= r1; ++row)
                std::fill(cells.begin() + ptrdiff_t(row) * gw + c0,
                          cells.begin() + ptrdiff_t(row) * gw + c1 + 1, char(1));
        }
}

std::vector<char> coveredCells(const Camera& novel, const Camera& view,
                               const ViewFootprint& footprint, const CoverageOptions& options) {
    std::vector<char> cells;
    coveredCells(novel, view, footprint, options, cells);
    return cells;
}

std::vector<int> selectCovering(std::span<const double> scores,
                                std::span<const std::span<const char>> cells, int count,
                                const CoverageOptions& options) {
    const size_t n = std::min(scores.size(), cells.size());
    std::vector<int> chosen;
    if (count <= 0 || n == 0) return chosen;
    size_t gridCells = 0;
    for (size_t i = 0; i < n; ++i) gridCells = std::max(gridCells, cells[i].size());
    std::vector<int> cover(gridCells, 0);
    std::vector<char> taken(n, 0);
    while (chosen.size() < size_t(count)) {
        int best = -1;
        double bestValue = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < n; ++i) {
            if (taken[i] || !std::isfinite(scores[i])) continue;
            size_t gain = 0;
            for (size_t c = 0; c < cells[i].size(); ++c)
                gain += size_t(cells[i][c] != 0 && cover[c] < options.viewsPerCell);
            const double value =
                scores[i] - (gridCells > 0 ? options.weight * double(gain) / double(gridCells) : 0.0);
            if (value < bestValue) {  // strict: ties to the better-ranked candidate
                bestValue = value;
                best = int(i);
            }
        }
        if (best < 0) break;
        taken[size_t(best)] = 1;
        chosen.push_back(best);
        for (size_t c = 0; c < cells[size_t(best)].size(); ++c)
            cover[c] += cells[size_t(best)][c] != 0;
    }
    return chosen;
}

}  // namespace tessera::ibr
