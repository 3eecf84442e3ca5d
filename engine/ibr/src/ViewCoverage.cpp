#include "tessera/ibr/ViewCoverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::ibr {

std::vector<char> coveredCells(const Camera& novel, std::span<const Eigen::Vector3f> points,
                               const CoverageOptions& options) {
    std::vector<char> cells;
    coveredCells(novel, points, options, cells);
    return cells;
}

void coveredCells(const Camera& novel, std::span<const Eigen::Vector3f> points,
                  const CoverageOptions& options, std::vector<char>& cells) {
    const int gw = std::max(1, options.gridWidth), gh = std::max(1, options.gridHeight);
    cells.assign(size_t(gw) * size_t(gh), 0);
    const int width = novel.width(), height = novel.height();
    if (width <= 0 || height <= 0) return;
    const Eigen::Matrix3f r = novel.rotation().cast<float>();
    const Eigen::Vector3f t = novel.translation().cast<float>();
    const auto& k = novel.intrinsics();
    const float sx = float(gw) / float(width), sy = float(gh) / float(height);
    for (const Eigen::Vector3f& x : points) {
        const Eigen::Vector3f c = r * x + t;
        if (!(c.z() > 1e-6f)) continue;  // behind the camera (or NaN)
        const float u = float(k.fx) * c.x() / c.z() + float(k.cx);
        const float v = float(k.fy) * c.y() / c.z() + float(k.cy);
        if (!(u >= 0 && v >= 0 && u < float(width) && v < float(height))) continue;
        const int cx = std::min(gw - 1, int(u * sx)), cy = std::min(gh - 1, int(v * sy));
        cells[size_t(cy) * size_t(gw) + size_t(cx)] = 1;
    }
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
