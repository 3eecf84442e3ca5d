#include "tessera/ibr/WarpPlausibility.h"

#include <cmath>

namespace tessera::ibr {
namespace {

double signedArea(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

}  // namespace

bool warpIsPlausible(std::span<const std::array<std::uint32_t, 3>> triangles,
                     std::span<const Eigen::Vector2d> warped,
                     std::span<const Eigen::Vector2d> fronto,
                     const WarpPlausibilityOptions& options) {
    if (triangles.empty() || warped.size() != fronto.size()) return false;
    const double bound = options.maxTriangleAreaRatio;
    for (const auto& t : triangles) {
        if (t[0] >= warped.size() || t[1] >= warped.size() || t[2] >= warped.size()) return false;
        const double w = signedArea(warped[t[0]], warped[t[1]], warped[t[2]]);
        const double f = signedArea(fronto[t[0]], fronto[t[1]], fronto[t[2]]);
        if (!std::isfinite(w) || !std::isfinite(f)) return false;
        if (!(std::abs(f) > 0) || w * f <= 0) return false;  // degenerate, or flipped
        const double ratio = std::abs(w) / std::abs(f);
        if (ratio > bound || ratio * bound < 1.0) return false;
    }
    return true;
}

std::vector<Eigen::Vector2d> frontoParallelMesh(std::span<const Eigen::Vector2d> sourceVertices,
                                                const Camera& source, double depth,
                                                const Camera& target) {
    std::vector<Eigen::Vector2d> out;
    out.reserve(sourceVertices.size());
    for (const Eigen::Vector2d& v : sourceVertices) {
        auto p = target.project(source.unproject(v, depth));
        if (!p) return {};
        out.push_back(*p);
    }
    return out;
}

std::vector<Eigen::Vector2d> plausibleWarp(std::span<const std::array<std::uint32_t, 3>> triangles,
                                           std::span<const Eigen::Vector2d> sourceVertices,
                                           const Camera& source, double frontoDepth,
                                           const Camera& target,
                                           std::vector<Eigen::Vector2d> warped,
                                           const WarpPlausibilityOptions& options) {
    std::vector<Eigen::Vector2d> fronto =
        frontoParallelMesh(sourceVertices, source, frontoDepth, target);
    if (fronto.empty() || fronto.size() != warped.size()) return warped;
    return warpIsPlausible(triangles, warped, fronto, options) ? std::move(warped)
                                                               : std::move(fronto);
}

}  // namespace tessera::ibr
