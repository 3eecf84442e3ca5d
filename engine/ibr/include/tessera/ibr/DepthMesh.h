#pragma once
// MESH, the fourth rendering method: a superpixel drawn as a grid of fixed 3D
// vertices at per-pixel depth, so that a curved or creased surface inside one superpixel is
// not flattened onto one plane (the per-view meshes of later IBR work, Hedman et al. 2016).
// The vertices are the source pixels of a square grid over the superpixel's box, pushed out
// to a depth fitted to the superpixel's real samples; each cell is the two triangles
// (00, 10, 11) and (00, 11, 01), as format::DepthMeshRecord says. The baker fits and scores
// it, the runtime draws it: both use depthAt, so what is scored is what is drawn.

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

struct DepthGrid {
    Eigen::Vector2d origin{0, 0};  // source pixel of vertex (0, 0)
    double cellSize = 1;
    int cols = 0, rows = 0;
    std::vector<double> depth;  // (cols + 1) * (rows + 1) camera z, row-major

    double& at(int c, int r) { return depth[static_cast<size_t>(r * (cols + 1) + c)]; }
    double at(int c, int r) const { return depth[static_cast<size_t>(r * (cols + 1) + c)]; }
    Eigen::Vector2d vertexPixel(int c, int r) const {
        return origin + cellSize * Eigen::Vector2d(c, r);
    }
};

struct DepthGridOptions {
    double cellSize = 12;     // pixels: 6 gave the same PSNR at twice the frame time
    int minSamples = 8;       // real samples a superpixel needs for a mesh
    // Gaussian reach of a sample, in cells: wider averages noise, narrower follows creases.
    // Where the samples are sparse it widens to the distance of the reachSamples-th nearest
    // sample, so that every vertex's fit sees enough of them.
    double reachCells = 0.75;
    int reachSamples = 6;
    // A vertex's depth stays within [min / ratio, max * ratio] of the samples' depths (a
    // fit extrapolated past the samples cannot run off).
    double depthClampRatio = 1.1;
    // Robustness: a sample whose inverse depth is more than this fraction off the weighted
    // median of those near a vertex is left out of that vertex's fit (stereo outliers).
    double outlierFraction = 0.05;
    // A grid one of whose cells spans more than this depth ratio between its corners has a
    // depth edge inside: drawn, it would stretch into streaks in the novel view (a rubber
    // sheet over the edge), so the superpixel gets no MESH.
    double maxCellDepthRatio = 1.05;
};

// Fits the grid over the pixel box [x0, x1) x [y0, y1) (pixel corners) to the samples
// (source pixels, camera depths): per vertex, a weighted least-squares affine fit of
// inverse depth to the samples near it (planes are affine in inverse depth, so a planar
// superpixel gives its plane), falling back to the weighted median where the fit is
// ill-conditioned. None with fewer than minSamples samples, or where a cell spans a depth
// edge (maxCellDepthRatio). Deterministic.
std::optional<DepthGrid> fitDepthGrid(int x0, int y0, int x1, int y1,
                                      std::span<const Eigen::Vector2d> pixels,
                                      std::span<const double> depths, const DepthGridOptions& options);

// The depth of the drawn surface at source pixel p: the triangle of the cell holding p,
// inverse depth interpolated linearly in the source image (exact for a flat triangle).
// Points outside the grid take the nearest cell's triangle, extrapolated.
double depthAt(const DepthGrid& grid, const Eigen::Vector2d& p);

// The 3D point the drawn surface puts at source pixel p.
inline Eigen::Vector3d pointAt(const Camera& camera, const DepthGrid& grid, const Eigen::Vector2d& p) {
    return camera.unproject(p, depthAt(grid, p));
}

}  // namespace tessera::ibr
