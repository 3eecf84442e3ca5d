#pragma once
// SWARP, the shape-preserving warp (Chaurasia et al. 2013): a
// triangle mesh over a superpixel and the least-squares system that moves its vertices so
// that the depth samples land where the target camera sees them while every triangle stays
// close to a similarity of itself. The system matrix does not depend on the target camera:
// it is built and factored once, and a frame's solve is a back-substitution (or one
// mat-vec with the dense operator).

#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Quad.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace tessera::ibr {

struct WarpMesh {
    PixelBox box;                           // the superpixel's bounding box (pixels)
    int cols = 0, rows = 0;                 // grid cells
    double cellWidth = 0, cellHeight = 0;   // <= the requested cell size, fits the box
    std::vector<Eigen::Vector2d> vertices;  // source positions (pixels), row-major grid order
    std::vector<std::array<std::uint32_t, 3>> triangles;  // two per kept cell, row-major
    std::vector<std::int32_t> cellTriangle;  // per cell: first triangle index, or -1 (dropped)
};

// Builds the mesh over the pixels minX..maxX, minY..maxY (inclusive) with cells of at most
// cellSize pixels (the grid is stretched to fit the box exactly). A cell is kept, as two
// triangles, when any pixel whose centre lies in it is inside the superpixel:
// inside(x, y) is asked for image pixel indices within the box. Only vertices of kept
// cells are kept (compacted in row-major order), so the output is deterministic. Fails for
// an empty box, a non-positive cell size, a grid over 1e6 cells or an empty mask.
Result<WarpMesh> buildWarpMesh(const std::function<bool(int x, int y)>& inside, int minX, int minY,
                               int maxX, int maxY, double cellSize);
// The same with a bitmap of the box (row-major, (maxX-minX+1) x (maxY-minY+1), non-zero =
// inside). Fails when the bitmap size does not match the box.
Result<WarpMesh> buildWarpMesh(std::span<const std::uint8_t> mask, int minX, int minY, int maxX,
                               int maxY, double cellSize);

// Checks a mesh from untrusted data (e.g. a package): finite vertices, triangle and cell
// indices in range, a consistent grid. buildWarpMesh's meshes always pass.
Status validateWarpMesh(const WarpMesh& mesh);

// Where a source point lies in the mesh: a triangle and barycentric coordinates. Points in
// no triangle are snapped to the closest point of the nearest triangle.
struct MeshLocation {
    std::uint32_t triangle = 0;
    Eigen::Vector3d barycentric = Eigen::Vector3d(1, 0, 0);
    bool snapped = false;
};
// The mesh must pass validateWarpMesh (else: triangle 0, or an empty location for a mesh
// without triangles). A non-finite point gives triangle 0. Safe for any point.
MeshLocation locateInMesh(const WarpMesh& mesh, const Eigen::Vector2d& point);

// Maps a source point through the warped mesh: same barycentric coordinates, in the same
// triangle of the warped vertices. Returns the point unchanged when warped.size() !=
// mesh.vertices.size() or the mesh has no triangles. The mesh must pass validateWarpMesh.
Eigen::Vector2d warpPoint(const WarpMesh& mesh, std::span<const Eigen::Vector2d> warped,
                          const Eigen::Vector2d& sourcePoint);

struct WarpOptions {
    double pointWeight = 1.0;       // w_p: scales every sample's own weight
    double similarityWeight = 1.0;  // w_s: per similarity residual (3 per triangle)
    // Tikhonov term: weight of || V' - (V + t) ||^2 per vertex, with V the source mesh and
    // t the weighted mean displacement of the samples (0 without samples). It fixes the
    // similarity term's null space (rotation and scale, plus translation without samples)
    // so that superpixels with 0 or 1 sample stay well-posed: 0 samples -> the mesh stays,
    // 1 sample -> the mesh translates rigidly. Small so it hardly biases the others.
    double regularisation = 1e-4;
};

class WarpSystem {
public:
    // Builds the normal equations of
    //   E = sum_k w_p w_k || sum_v b_kv V'_v - p_k ||^2
    //     + w_s sum_tri sum_corners || V'_a - (V'_b + u (V'_c - V'_b) + v R90 (V'_c - V'_b)) ||^2
    //     + regularisation * sum_v || V'_v - (V_v + t) ||^2
    // and factors them (dense LDLT; the matrix is SPD). Each corner of each triangle is
    // expressed in the frame of its opposite edge (a symmetric form of the paper's term).
    // sources: the samples' 2D positions in the source view; weights: per sample (empty ->
    // all 1; e.g. synthetic samples weighted less). Fails for a mesh without triangles or
    // over 1024 vertices (the dense matrix), mismatched sizes, non-finite positions or
    // non-positive weights. Safe for untrusted input.
    static Result<WarpSystem> build(const WarpMesh& mesh, std::span<const Eigen::Vector2d> sources,
                                    std::span<const double> weights = {},
                                    const WarpOptions& options = {});

    std::size_t vertexCount() const { return m_vertexCount; }
    std::size_t sampleCount() const { return m_locations.size(); }
    // Host memory it holds (the factor and the per-sample tables), for streaming budgets.
    std::size_t bytes() const;
    const MeshLocation& sampleLocation(std::size_t k) const { return m_locations[k]; }

    // New vertex positions for the samples' target positions (pixels in the target view,
    // targets.size() == sampleCount()): a back-substitution with the stored factorisation.
    Result<std::vector<Eigen::Vector2d>> solve(std::span<const Eigen::Vector2d> targets) const;

    // The same solve as an affine map: V' = denseOperator() * p + denseOffset(), with
    // p = (x_0, y_0, x_1, y_1, ...) the targets (2K) and V' likewise interleaved (2V).
    // The operator is (A^T A)^-1 A_p^T W plus the regulariser's share; one mat-vec per frame
    // (GPU or SIMD). Computed on demand (2V back-substitutions).
    Eigen::MatrixXd denseOperator() const;
    Eigen::VectorXd denseOffset() const;

private:
    Eigen::VectorXd rhs(std::span<const Eigen::Vector2d> targets) const;

    std::size_t m_vertexCount = 0;
    std::vector<MeshLocation> m_locations;
    std::vector<double> m_weights;  // w_p * w_k
    std::vector<Eigen::Vector2d> m_sources;
    std::vector<Eigen::Vector2d> m_sourceVertices;
    std::vector<std::array<std::uint32_t, 3>> m_triangles;
    double m_regularisation = 0;
    Eigen::LDLT<Eigen::MatrixXd> m_factor;
};

// Depth for z-ordering a warped superpixel: the median camera depth of its samples' world
// points in `target` (mean of the middle two for an even count), ignoring points behind the
// camera or non-finite. Nothing when no point is in front.
std::optional<double> medianDepth(const Camera& target, std::span<const Eigen::Vector3d> points);

}  // namespace tessera::ibr
