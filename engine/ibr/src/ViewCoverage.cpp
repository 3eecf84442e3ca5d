#include "tessera/ibr/ViewCoverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::ibr {

std::vector<FootprintQuad> viewFootprint(const Camera& view,
                                         std::span<const Eigen::Vector2f> centres,
                                         std::span<const float> depths) {
    std::vector<FootprintQuad> quads;
    const int width = view.width(), height = view.height();
    if (width <= 0 || height <= 0) return quads;
    const double cw = double(width) / kFootprintCellsX, ch = double(height) / kFootprintCellsY;
    std::vector<std::vector<float>> cellDepths(size_t(kFootprintCellsX) * kFootprintCellsY);
    for (size_t i = 0; i < centres.size() && i < depths.size(); ++i) {
        const Eigen::Vector2f& p = centres[i];
        if (!(depths[i] > 0) || !std::isfinite(depths[i]) || !(p.x() >= 0 && p.y() >= 0 &&
                                                               p.x() < width && p.y() < height))
            continue;
        const int cx = std::min(kFootprintCellsX - 1, int(p.x() / cw));
        const int cy = std::min(kFootprintCellsY - 1, int(p.y() / ch));
        cellDepths[size_t(cy) * kFootprintCellsX + size_t(cx)].push_back(depths[i]);
    }
    for (int cy = 0; cy < kFootprintCellsY; ++cy)
        for (int cx = 0; cx < kFootprintCellsX; ++cx) {
            auto& d = cellDepths[size_t(cy) * kFootprintCellsX + size_t(cx)];
            if (d.empty()) continue;
            std::nth_element(d.begin(), d.begin() + ptrdiff_t(d.size() / 2), d.end());
            const double z = d[d.size() / 2];
            auto corner = [&](int x, int y) {
                return view.unproject(Eigen::Vector2d(x * cw, y * ch), z).cast<float>().eval();
            };
            quads.push_back({corner(cx, cy), corner(cx + 1, cy), corner(cx + 1, cy + 1),
                             corner(cx, cy + 1)});
        }
    return quads;
}

void coveredCells(const Camera& novel, std::span<const FootprintQuad> footprint,
                  const CoverageOptions& options, std::vector<char>& cells) {
    const int gw = std::max(1, options.gridWidth), gh = std::max(1, options.gridHeight);
    cells.assign(size_t(gw) * size_t(gh), 0);
    const int width = novel.width(), height = novel.height();
    if (width <= 0 || height <= 0) return;
    const Eigen::Matrix3f r = novel.rotation().cast<float>();
    const Eigen::Vector3f t = novel.translation().cast<float>();
    const auto& k = novel.intrinsics();
    const float sx = float(gw) / float(width), sy = float(gh) / float(height);
    for (const FootprintQuad& quad : footprint) {
        float u0 = INFINITY, v0 = INFINITY, u1 = -INFINITY, v1 = -INFINITY;
        bool inFront = true;
        for (const Eigen::Vector3f& x : quad) {
            const Eigen::Vector3f c = r * x + t;
            if (!(c.z() > 1e-6f)) {  // behind the camera (or NaN): no bounded projection
                inFront = false;
                break;
            }
            const float u = float(k.fx) * c.x() / c.z() + float(k.cx);
            const float v = float(k.fy) * c.y() / c.z() + float(k.cy);
            if (!std::isfinite(u) || !std::isfinite(v)) {  // a hostile package's corners
                inFront = false;
                break;
            }
            u0 = std::min(u0, u);
            u1 = std::max(u1, u);
            v0 = std::min(v0, v);
            v1 = std::max(v1, v);
        }
        if (!inFront || !(u1 > 0 && v1 > 0 && u0 < float(width) && v0 < float(height))) continue;
        // The cells the box [u0, u1) x [v0, v1) overlaps (a box ending on a cell's edge does
        // not reach into it).
        constexpr float kEdge = 1e-3f;
        // Clamped in float first: no out-of-range conversion to int.
        const int c0 = int(std::floor(std::max(u0 * sx, 0.0f)));
        const int c1 = std::min(gw - 1, int(std::ceil(std::min(u1 * sx, float(gw)) - kEdge)) - 1);
        const int r0 = int(std::floor(std::max(v0 * sy, 0.0f)));
        const int r1 = std::min(gh - 1, int(std::ceil(std::min(v1 * sy, float(gh)) - kEdge)) - 1);
        for (int y = r0; y <= r1; ++y)
            std::fill(cells.begin() + ptrdiff_t(y) * gw + c0, cells.begin() + ptrdiff_t(y) * gw + c1 + 1,
                      char(1));
    }
}

std::vector<char> coveredCells(const Camera& novel, std::span<const FootprintQuad> footprint,
                               const CoverageOptions& options) {
    std::vector<char> cells;
    coveredCells(novel, footprint, options, cells);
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
