// The SWARP mesh: a regular grid over a superpixel's box, cells kept where they touch it.
#include "tessera/ibr/Warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tessera::ibr {
namespace {

constexpr long kMaxCells = 1'000'000;

Eigen::Vector3d barycentric(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d v0 = b - a, v1 = c - a, v2 = p - a;
    const double den = v0.x() * v1.y() - v1.x() * v0.y();
    const double l1 = (v2.x() * v1.y() - v1.x() * v2.y()) / den;
    const double l2 = (v0.x() * v2.y() - v2.x() * v0.y()) / den;
    return {1 - l1 - l2, l1, l2};
}

// Closest point to p on segment ab, as the parameter s in [0, 1] of a + s (b - a).
double closestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    return len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

}  // namespace

Result<WarpMesh> buildWarpMesh(const std::function<bool(int x, int y)>& inside, int minX, int minY,
                               int maxX, int maxY, double cellSize) {
    if (maxX < minX || maxY < minY)
        return makeError("warp mesh: empty box ({}, {})-({}, {})", minX, minY, maxX, maxY);
    if (!(cellSize > 0) || !std::isfinite(cellSize))
        return makeError("warp mesh: invalid cell size {}", cellSize);
    WarpMesh mesh;
    mesh.box = PixelBox::fromPixels(minX, minY, maxX, maxY);
    const double w = mesh.box.width(), h = mesh.box.height();
    const double cols = std::ceil(w / cellSize), rows = std::ceil(h / cellSize);
    if (cols * rows > double(kMaxCells))
        return makeError("warp mesh: {} x {} cells is too many", cols, rows);
    mesh.cols = int(cols);
    mesh.rows = int(rows);
    mesh.cellWidth = w / mesh.cols;
    mesh.cellHeight = h / mesh.rows;

    // Cells that contain the centre of a superpixel pixel.
    std::vector<char> keep(std::size_t(mesh.cols) * std::size_t(mesh.rows), 0);
    bool any = false;
    for (int y = minY; y <= maxY; ++y) {
        const int r = std::min(mesh.rows - 1, int((y - minY + 0.5) / mesh.cellHeight));
        for (int x = minX; x <= maxX; ++x) {
            if (!inside(x, y)) continue;
            const int c = std::min(mesh.cols - 1, int((x - minX + 0.5) / mesh.cellWidth));
            keep[std::size_t(r) * std::size_t(mesh.cols) + std::size_t(c)] = 1;
            any = true;
        }
    }
    if (!any) return makeError("warp mesh: the mask is empty");

    // Compact the grid vertices of kept cells in row-major order.
    const int vcols = mesh.cols + 1;
    std::vector<std::int32_t> index(std::size_t(vcols) * std::size_t(mesh.rows + 1), -1);
    auto gridIndex = [&](int c, int r) {
        return std::size_t(r) * std::size_t(vcols) + std::size_t(c);
    };
    for (int r = 0; r < mesh.rows; ++r)
        for (int c = 0; c < mesh.cols; ++c)
            if (keep[std::size_t(r) * std::size_t(mesh.cols) + std::size_t(c)])
                for (int dr = 0; dr <= 1; ++dr)
                    for (int dc = 0; dc <= 1; ++dc) index[gridIndex(c + dc, r + dr)] = 0;
    for (int r = 0; r <= mesh.rows; ++r)
        for (int c = 0; c <= mesh.cols; ++c) {
            auto& i = index[gridIndex(c, r)];
            if (i < 0) continue;
            i = std::int32_t(mesh.vertices.size());
            mesh.vertices.emplace_back(mesh.box.x0 + c * mesh.cellWidth,
                                       mesh.box.y0 + r * mesh.cellHeight);
        }
    mesh.cellTriangle.assign(keep.size(), -1);
    for (int r = 0; r < mesh.rows; ++r)
        for (int c = 0; c < mesh.cols; ++c) {
            if (!keep[std::size_t(r) * std::size_t(mesh.cols) + std::size_t(c)]) continue;
            const auto a = std::uint32_t(index[gridIndex(c, r)]);
            const auto b = std::uint32_t(index[gridIndex(c + 1, r)]);
            const auto d = std::uint32_t(index[gridIndex(c + 1, r + 1)]);
            const auto e = std::uint32_t(index[gridIndex(c, r + 1)]);
            mesh.cellTriangle[std::size_t(r) * std::size_t(mesh.cols) + std::size_t(c)] =
                std::int32_t(mesh.triangles.size());
            mesh.triangles.push_back({a, b, d});
            mesh.triangles.push_back({a, d, e});
        }
    return mesh;
}

Result<WarpMesh> buildWarpMesh(std::span<const std::uint8_t> mask, int minX, int minY, int maxX,
                               int maxY, double cellSize) {
    const long w = long(maxX) - minX + 1, h = long(maxY) - minY + 1;
    if (w <= 0 || h <= 0 || std::size_t(w) * std::size_t(h) != mask.size())
        return makeError("warp mesh: mask of {} bytes does not match a {} x {} box", mask.size(), w,
                         h);
    return buildWarpMesh(
        [&](int x, int y) {
            return mask[std::size_t(y - minY) * std::size_t(w) + std::size_t(x - minX)] != 0;
        },
        minX, minY, maxX, maxY, cellSize);
}

Status validateWarpMesh(const WarpMesh& mesh) {
    if (mesh.triangles.empty()) return makeError("warp mesh: no triangles");
    for (const auto& v : mesh.vertices)
        if (!v.allFinite()) return makeError("warp mesh: non-finite vertex");
    for (const auto& t : mesh.triangles)
        for (auto v : t)
            if (v >= mesh.vertices.size())
                return makeError("warp mesh: vertex index {} of {}", v, mesh.vertices.size());
    const bool grid = mesh.cols > 0 && mesh.rows > 0 &&
                      mesh.cellTriangle.size() == std::size_t(mesh.cols) * std::size_t(mesh.rows);
    if (!grid || !(mesh.cellWidth > 0) || !(mesh.cellHeight > 0))
        return makeError("warp mesh: inconsistent grid");
    for (auto first : mesh.cellTriangle)
        if (first >= 0 && std::size_t(first) + 2 > mesh.triangles.size())
            return makeError("warp mesh: cell triangle {} out of range", first);
    return {};
}

MeshLocation locateInMesh(const WarpMesh& mesh, const Eigen::Vector2d& point) {
    auto tri = [&](std::uint32_t t, int corner) {
        return mesh.vertices[mesh.triangles[t][std::size_t(corner)]];
    };
    constexpr double kEps = 1e-9;
    if (mesh.triangles.empty() || !point.allFinite()) return MeshLocation{};
    // Fast path: the grid cell under the point (clamped in double: no overflowing casts).
    if (mesh.cellWidth > 0 && mesh.cellHeight > 0 && mesh.cols > 0 && mesh.rows > 0 &&
        mesh.cellTriangle.size() == std::size_t(mesh.cols) * std::size_t(mesh.rows)) {
        const int c = int(std::clamp(std::floor((point.x() - mesh.box.x0) / mesh.cellWidth), 0.0,
                                     double(mesh.cols - 1)));
        const int r = int(std::clamp(std::floor((point.y() - mesh.box.y0) / mesh.cellHeight), 0.0,
                                     double(mesh.rows - 1)));
        const std::int32_t first =
            mesh.cellTriangle[std::size_t(r) * std::size_t(mesh.cols) + std::size_t(c)];
        if (first >= 0 && std::size_t(first) + 2 <= mesh.triangles.size())
            for (std::uint32_t t = std::uint32_t(first); t < std::uint32_t(first) + 2; ++t) {
                const Eigen::Vector3d b = barycentric(point, tri(t, 0), tri(t, 1), tri(t, 2));
                if (b.minCoeff() >= -kEps) return MeshLocation{t, b, false};
            }
    }
    // Snap: the closest point over all triangles (ties: the lowest triangle index).
    MeshLocation best;
    double bestDist = std::numeric_limits<double>::infinity();
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const Eigen::Vector3d inside = barycentric(point, tri(t, 0), tri(t, 1), tri(t, 2));
        if (inside.minCoeff() >= -kEps) return MeshLocation{t, inside, false};
        for (int e = 0; e < 3; ++e) {
            const Eigen::Vector2d a = tri(t, e), b = tri(t, (e + 1) % 3);
            const double s = closestOnSegment(point, a, b);
            const double dist = (point - (a + s * (b - a))).squaredNorm();
            if (dist < bestDist) {
                bestDist = dist;
                Eigen::Vector3d bc = Eigen::Vector3d::Zero();
                bc(e) = 1 - s;
                bc((e + 1) % 3) = s;
                best = MeshLocation{t, bc, true};
            }
        }
    }
    return best;
}

Eigen::Vector2d warpPoint(const WarpMesh& mesh, std::span<const Eigen::Vector2d> warped,
                          const Eigen::Vector2d& sourcePoint) {
    if (mesh.triangles.empty() || warped.size() != mesh.vertices.size()) return sourcePoint;
    const MeshLocation loc = locateInMesh(mesh, sourcePoint);
    const auto& t = mesh.triangles[loc.triangle];
    return loc.barycentric(0) * warped[t[0]] + loc.barycentric(1) * warped[t[1]] +
           loc.barycentric(2) * warped[t[2]];
}

}  // namespace tessera::ibr
