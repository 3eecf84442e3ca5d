#pragma once
// Guarding SWARP against its one catastrophic failure: a superpixel whose depth samples lie
// at two depths (foliage with the facade seen through it, a sky superpixel that caught a few
// leaves) gets conflicting targets, and the least-squares warp resolves the conflict by
// stretching the whole mesh, far beyond what any single depth would do. Measured on the
// synthetic street: a handful of such superpixels smear across the sky and cost selective
// rendering most of a decibel. The check compares the warp with the fronto-parallel
// reprojection of the same mesh (FPLAN's geometry): a warp that flips a triangle or changes
// the mesh's area by more than a factor of `maxAreaRatio` relative to it is implausible,
// and the caller draws the fronto-parallel mesh instead.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

struct WarpPlausibilityOptions {
    double maxAreaRatio = 2.0;  // warped area / fronto-parallel area, and its inverse
};

// warped and fronto: the mesh's vertices in the target image, by the warp and by the
// fronto-parallel plane. True when no triangle flips (relative to `fronto`) and the total
// area ratio stays within the bound. Empty meshes and degenerate reference areas are
// implausible (nothing sensible to draw from the warp).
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
