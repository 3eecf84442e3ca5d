#pragma once
// Guarding SWARP against its one catastrophic failure: a superpixel whose depth samples lie
// at two depths (foliage with the facade seen through it, a sky superpixel that caught a few
// leaves, a superpixel straddling a tree trunk's silhouette) gets conflicting targets, and the
// least-squares warp resolves the conflict by stretching the mesh between them, far beyond
// what any single surface would do: a handful of such superpixels smear across the sky, and
// trunk-coloured slivers bend onto the wall behind. The check compares
// the warp with the fronto-parallel reprojection of the same mesh (FPLAN's geometry): a warp
// that flips a triangle, or changes any triangle's area by more than a factor of
// `maxTriangleAreaRatio` relative to it, is implausible, and the caller draws the
// fronto-parallel mesh instead. A warp may bend a superpixel (that is what it is for: small
// triangles of a slanted or curved surface change area by a few percent between nearby
// views), not tear it.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

struct WarpPlausibilityOptions {
    // Per triangle: warped area / fronto-parallel area, and its inverse. A looser bound lets
    // smears through; a tighter one gains little more on the synthetic street and leaves a
    // warp less room to bend a real surface.
    double maxTriangleAreaRatio = 1.5;
};

// warped and fronto: the mesh's vertices in the target image, by the warp and by the
// fronto-parallel plane. True when no triangle flips (relative to `fronto`) and every
// triangle's area ratio stays within the bound. Empty meshes and degenerate reference
// triangles are implausible (nothing sensible to draw from the warp).
bool warpIsPlausible(std::span<const std::array<std::uint32_t, 3>> triangles,
                     std::span<const Eigen::Vector2d> warped,
                     std::span<const Eigen::Vector2d> fronto,
                     const WarpPlausibilityOptions& options = {});

// The mesh as FPLAN would draw it in `target`: every source-image vertex through the
// fronto-parallel plane at `depth` in `source`. Empty when a vertex falls behind `target`.
std::vector<Eigen::Vector2d> frontoParallelMesh(std::span<const Eigen::Vector2d> sourceVertices,
                                                const Camera& source, double depth,
                                                const Camera& target);

// What to draw for a solved warp: `warped` itself when plausible against the
// fronto-parallel mesh, else that mesh; `warped` too when the fronto-parallel mesh does not
// exist (a vertex behind `target`), as there is nothing better to draw. The runtime and the
// baker's scoring both call this, so the labels score exactly what is drawn.
std::vector<Eigen::Vector2d> plausibleWarp(std::span<const std::array<std::uint32_t, 3>> triangles,
                                           std::span<const Eigen::Vector2d> sourceVertices,
                                           const Camera& source, double frontoDepth,
                                           const Camera& target,
                                           std::vector<Eigen::Vector2d> warped,
                                           const WarpPlausibilityOptions& options = {});

}  // namespace tessera::ibr
