#pragma once
// The per-frame SWARP work on the CPU: for each superpixel drawn with SWARP, the targets
// (its samples projected into the novel camera), one back-substitution with the factored
// system, a plausibility check (ibr/WarpPlausibility.h: a torn warp is drawn as the
// fronto-parallel mesh) and the triangle list of the warped mesh at the superpixel's median depth.

#include <cstdint>
#include <vector>

#include "tessera/frame/ViewData.h"
#include "tessera/frame/WarpVertex.h"

namespace tessera::frame {

// Appends the warped triangles (3 vertices each) of the given warps of `view` to `out`,
// in the order of `warps` (deterministic, also with threads). Superpixels whose samples are
// all behind the novel camera are skipped. Returns the number of superpixels drawn.
uint32_t solveWarps(const ViewData& view, const std::vector<uint32_t>& warps,
                    const ibr::Camera& novel, std::vector<WarpVertex>& out);

}  // namespace tessera::frame
