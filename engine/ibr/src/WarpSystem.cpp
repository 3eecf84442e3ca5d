// The SWARP least-squares system: built and factored once per superpixel, solved per frame.
#include "tessera/ibr/Warp.h"

#include <algorithm>
#include <cmath>

namespace tessera::ibr {
namespace {

// Unknowns are interleaved: x of vertex v at 2v, y at 2v + 1.
Eigen::Index xi(std::uint32_t v) {
    return Eigen::Index(2 * v);
}
Eigen::Index yi(std::uint32_t v) {
    return Eigen::Index(2 * v + 1);
}

// The normal matrix is dense (2V x 2V doubles): 1024 vertices make 32 MiB. A superpixel
// needs 320 x 320 px at 10 px cells to get there; larger ones are refused, not allocated.
constexpr std::size_t kMaxVertices = 1024;

// Adds w * r r^T to n for a sparse residual row r (indices, coefficients).
template <std::size_t N>
void addRow(Eigen::MatrixXd& n, const std::array<Eigen::Index, N>& idx,
            const std::array<double, N>& coef, double w) {
    for (std::size_t i = 0; i < N; ++i)
        for (std::size_t j = 0; j < N; ++j) n(idx[i], idx[j]) += w * coef[i] * coef[j];
}

}  // namespace

Result<WarpSystem> WarpSystem::build(const WarpMesh& mesh, std::span<const Eigen::Vector2d> sources,
                                     std::span<const double> weights, const WarpOptions& options) {
    if (auto valid = validateWarpMesh(mesh); !valid) return valid.error();
    if (!weights.empty() && weights.size() != sources.size())
        return makeError("warp system: {} weights for {} samples", weights.size(), sources.size());
    if (!(options.pointWeight > 0) || !(options.similarityWeight >= 0) ||
        !(options.regularisation > 0) || !std::isfinite(options.pointWeight) ||
        !std::isfinite(options.similarityWeight) || !std::isfinite(options.regularisation))
        return makeError("warp system: weights must be finite, w_p and regularisation > 0");
    if (mesh.vertices.size() > kMaxVertices)
        return makeError("warp system: {} vertices, at most {} supported (use larger cells)",
                         mesh.vertices.size(), kMaxVertices);
    WarpSystem sys;
    sys.m_vertexCount = mesh.vertices.size();
    sys.m_sourceVertices = mesh.vertices;
    sys.m_triangles = mesh.triangles;
    sys.m_regularisation = options.regularisation;
    const auto n2 = Eigen::Index(2 * sys.m_vertexCount);
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n2, n2);

    for (std::size_t k = 0; k < sources.size(); ++k) {
        const double wk = weights.empty() ? 1.0 : weights[k];
        if (!sources[k].allFinite()) return makeError("warp system: sample {} is not finite", k);
        if (!(wk > 0) || !std::isfinite(wk))
            return makeError("warp system: sample {} has weight {}", k, wk);
        const MeshLocation loc = locateInMesh(mesh, sources[k]);
        const auto& t = mesh.triangles[loc.triangle];
        const double w = options.pointWeight * wk;
        const std::array<double, 3> b{loc.barycentric(0), loc.barycentric(1), loc.barycentric(2)};
        addRow<3>(normal, {xi(t[0]), xi(t[1]), xi(t[2])}, b, w);
        addRow<3>(normal, {yi(t[0]), yi(t[1]), yi(t[2])}, b, w);
        sys.m_locations.push_back(loc);
        sys.m_weights.push_back(w);
        // The sample as the source mesh sees it (differs from sources[k] only when snapped).
        sys.m_sources.push_back(b[0] * mesh.vertices[t[0]] + b[1] * mesh.vertices[t[1]] +
                                b[2] * mesh.vertices[t[2]]);
    }

    // Similarity: each corner a in the frame of its opposite edge (b, c):
    // V_a = V_b + u (V_c - V_b) + v R90 (V_c - V_b), R90 (x, y) = (-y, x).
    const double ws = options.similarityWeight;
    for (const auto& t : mesh.triangles)
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t a = t[std::size_t(corner)], b = t[std::size_t((corner + 1) % 3)],
                                c = t[std::size_t((corner + 2) % 3)];
            const Eigen::Vector2d e = mesh.vertices[c] - mesh.vertices[b];
            const Eigen::Vector2d d = mesh.vertices[a] - mesh.vertices[b];
            const double len2 = e.squaredNorm();
            if (!(len2 > 0)) return makeError("warp system: degenerate triangle");
            const double u = d.dot(e) / len2;
            const double v = d.dot(Eigen::Vector2d(-e.y(), e.x())) / len2;
            // x residual: xa + (u-1) xb - u xc - v yb + v yc
            // y residual: ya + (u-1) yb - u yc + v xb - v xc
            addRow<5>(normal, {xi(a), xi(b), xi(c), yi(b), yi(c)}, {1, u - 1, -u, -v, v}, ws);
            addRow<5>(normal, {yi(a), yi(b), yi(c), xi(b), xi(c)}, {1, u - 1, -u, v, -v}, ws);
        }
    normal.diagonal().array() += options.regularisation;

    sys.m_factor.compute(normal);
    if (sys.m_factor.info() != Eigen::Success || !sys.m_factor.isPositive())
        return makeError("warp system: factorisation failed");
    return sys;
}

Eigen::VectorXd WarpSystem::rhs(std::span<const Eigen::Vector2d> targets) const {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(Eigen::Index(2 * m_vertexCount));
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    double total = 0;
    for (std::size_t k = 0; k < targets.size(); ++k) {
        const auto& loc = m_locations[k];
        const auto& t = m_triangles[loc.triangle];
        for (int i = 0; i < 3; ++i) {
            r(xi(t[std::size_t(i)])) += m_weights[k] * loc.barycentric(i) * targets[k].x();
            r(yi(t[std::size_t(i)])) += m_weights[k] * loc.barycentric(i) * targets[k].y();
        }
        shift += m_weights[k] * (targets[k] - m_sources[k]);
        total += m_weights[k];
    }
    if (total > 0) shift /= total;
    for (std::size_t v = 0; v < m_vertexCount; ++v) {
        const Eigen::Vector2d prior = m_sourceVertices[v] + shift;
        r(xi(std::uint32_t(v))) += m_regularisation * prior.x();
        r(yi(std::uint32_t(v))) += m_regularisation * prior.y();
    }
    return r;
}

Result<std::vector<Eigen::Vector2d>> WarpSystem::solve(
    std::span<const Eigen::Vector2d> targets) const {
    if (targets.size() != m_locations.size())
        return makeError("warp solve: {} targets for {} samples", targets.size(),
                         m_locations.size());
    const Eigen::VectorXd x = m_factor.solve(rhs(targets));
    std::vector<Eigen::Vector2d> out(m_vertexCount);
    for (std::size_t v = 0; v < m_vertexCount; ++v)
        out[v] = Eigen::Vector2d(x(xi(std::uint32_t(v))), x(yi(std::uint32_t(v))));
    return out;
}

Eigen::MatrixXd WarpSystem::denseOperator() const {
    // Right-hand side as B p + c: B holds the data term and the prior's shift share.
    const auto n2 = Eigen::Index(2 * m_vertexCount), k2 = Eigen::Index(2 * m_locations.size());
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n2, k2);
    double total = 0;
    for (double w : m_weights) total += w;
    for (std::size_t k = 0; k < m_locations.size(); ++k) {
        const auto& loc = m_locations[k];
        const auto& t = m_triangles[loc.triangle];
        const auto col = Eigen::Index(2 * k);
        for (int i = 0; i < 3; ++i) {
            b(xi(t[std::size_t(i)]), col) += m_weights[k] * loc.barycentric(i);
            b(yi(t[std::size_t(i)]), col + 1) += m_weights[k] * loc.barycentric(i);
        }
        const double share = m_regularisation * m_weights[k] / total;
        for (std::size_t v = 0; v < m_vertexCount; ++v) {
            b(xi(std::uint32_t(v)), col) += share;
            b(yi(std::uint32_t(v)), col + 1) += share;
        }
    }
    return m_factor.solve(b);
}

Eigen::VectorXd WarpSystem::denseOffset() const {
    // The right-hand side for targets = 0.
    return m_factor.solve(
        rhs(std::vector<Eigen::Vector2d>(m_locations.size(), Eigen::Vector2d::Zero())));
}

std::optional<double> medianDepth(const Camera& target, std::span<const Eigen::Vector3d> points) {
    std::vector<double> depths;
    for (const auto& p : points) {
        if (!p.allFinite()) continue;
        const double z = target.depthOf(p);
        if (z > 0 && std::isfinite(z)) depths.push_back(z);
    }
    if (depths.empty()) return std::nullopt;
    std::sort(depths.begin(), depths.end());
    const std::size_t mid = depths.size() / 2;
    return depths.size() % 2 ? depths[mid] : 0.5 * (depths[mid - 1] + depths[mid]);
}

std::size_t WarpSystem::bytes() const {
    return sizeof(*this) + std::size_t(m_factor.matrixLDLT().size()) * sizeof(double) +
           std::size_t(m_factor.vectorD().size()) * sizeof(double) * 2 +
           m_locations.capacity() * sizeof(MeshLocation) + m_weights.capacity() * sizeof(double) +
           (m_sources.capacity() + m_sourceVertices.capacity()) * sizeof(Eigen::Vector2d) +
           m_triangles.capacity() * sizeof(m_triangles[0]);
}

}  // namespace tessera::ibr
