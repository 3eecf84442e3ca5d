#include "tessera/ibr/DepthMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera::ibr {

std::optional<DepthGrid> fitDepthGrid(int x0, int y0, int x1, int y1,
                                      std::span<const Eigen::Vector2d> pixels,
                                      std::span<const double> depths, const DepthGridOptions& options) {
    if (pixels.size() != depths.size() || static_cast<int>(pixels.size()) < std::max(1, options.minSamples) ||
        !(options.cellSize > 0) || x1 <= x0 || y1 <= y0)
        return std::nullopt;
    double lo = depths[0], hi = depths[0];
    for (double d : depths) {
        if (!(std::isfinite(d) && d > 0)) return std::nullopt;
        lo = std::min(lo, d), hi = std::max(hi, d);
    }
    DepthGrid grid;
    grid.origin = Eigen::Vector2d(x0, y0);
    grid.cellSize = options.cellSize;
    grid.cols = std::max(1, static_cast<int>(std::ceil((x1 - x0) / options.cellSize)));
    grid.rows = std::max(1, static_cast<int>(std::ceil((y1 - y0) / options.cellSize)));
    grid.depth.assign(static_cast<size_t>((grid.cols + 1) * (grid.rows + 1)), 0.0);
    struct Weighted {
        double inverse, weight;
        size_t index;
    };
    std::vector<Weighted> weighted;
    const size_t kth = static_cast<size_t>(std::clamp(options.reachSamples, 1, static_cast<int>(pixels.size()))) - 1;
    std::vector<double> distances(pixels.size());
    const double lower = lo / options.depthClampRatio, upper = hi * options.depthClampRatio;
    for (int r = 0; r <= grid.rows; ++r)
        for (int c = 0; c <= grid.cols; ++c) {
            const Eigen::Vector2d v = grid.vertexPixel(c, r);
            for (size_t k = 0; k < pixels.size(); ++k) distances[k] = (pixels[k] - v).norm();
            std::nth_element(distances.begin(), distances.begin() + static_cast<long>(kth), distances.end());
            const double sigma = std::max(options.reachCells * options.cellSize, distances[kth]);
            // The weighted median of the inverse depths near the vertex: the reference that
            // outliers are measured against, and the fallback.
            weighted.clear();
            for (size_t k = 0; k < pixels.size(); ++k) {
                // A floor on the weight: a vertex far from every sample still gets a value.
                const double w = std::exp(-0.5 * (pixels[k] - v).squaredNorm() / (sigma * sigma)) + 1e-9;
                weighted.push_back({1.0 / depths[k], w, k});
            }
            std::sort(weighted.begin(), weighted.end(), [](const Weighted& a, const Weighted& b) {
                return a.inverse < b.inverse || (a.inverse == b.inverse && a.index < b.index);
            });
            double total = 0;
            for (const auto& s : weighted) total += s.weight;
            double median = weighted.back().inverse, running = 0;
            for (const auto& s : weighted)
                if ((running += s.weight) >= 0.5 * total) {
                    median = s.inverse;
                    break;
                }
            // Weighted least squares of inverse depth = a + b dx + c dy (dx, dy in cells),
            // over the samples that agree with the median.
            Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
            Eigen::Vector3d atb = Eigen::Vector3d::Zero();
            double wsum = 0;
            for (const auto& s : weighted) {
                if (std::abs(s.inverse / median - 1) > options.outlierFraction) continue;
                const Eigen::Vector2d d = (pixels[s.index] - v) / options.cellSize;
                const Eigen::Vector3d a(1.0, d.x(), d.y());
                ata += s.weight * a * a.transpose();
                atb += s.weight * s.inverse * a;
                wsum += s.weight;
            }
            double inverse = median;
            // Well-conditioned fits only: the smallest eigenvalue of the normalised normal
            // matrix says whether the weighted samples span both directions.
            const Eigen::Matrix3d normal = ata / wsum;
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normal, Eigen::EigenvaluesOnly);
            if (eig.eigenvalues()(0) > 0.05) {
                const Eigen::Vector3d x = normal.ldlt().solve(atb / wsum);
                if (std::isfinite(x(0)) && x(0) > 0) inverse = x(0);
            }
            // Rounded to float as the package stores it: what is scored is what is drawn.
            grid.at(c, r) = static_cast<float>(std::clamp(1.0 / inverse, lower, upper));
        }
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c) {
            const std::array<double, 4> z{grid.at(c, r), grid.at(c + 1, r), grid.at(c, r + 1), grid.at(c + 1, r + 1)};
            if (*std::max_element(z.begin(), z.end()) > options.maxCellDepthRatio * *std::min_element(z.begin(), z.end()))
                return std::nullopt;
        }
    return grid;
}

double depthAt(const DepthGrid& grid, const Eigen::Vector2d& p) {
    const Eigen::Vector2d g = (p - grid.origin) / grid.cellSize;
    const int c = std::clamp(static_cast<int>(std::floor(g.x())), 0, grid.cols - 1);
    const int r = std::clamp(static_cast<int>(std::floor(g.y())), 0, grid.rows - 1);
    const double u = g.x() - c, v = g.y() - r;
    const double i00 = 1.0 / grid.at(c, r), i11 = 1.0 / grid.at(c + 1, r + 1);
    double inverse;
    if (u >= v) {  // triangle (00, 10, 11)
        inverse = (1 - u) * i00 + (u - v) / grid.at(c + 1, r) + v * i11;
    } else {  // triangle (00, 11, 01)
        inverse = (1 - v) * i00 + u * i11 + (v - u) / grid.at(c, r + 1);
    }
    // Only an extrapolation far outside the grid can reach the camera plane.
    return inverse > 0 ? 1.0 / inverse : grid.at(c, r);
}

}  // namespace tessera::ibr
