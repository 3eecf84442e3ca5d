#pragma once
// One vertex of the per-frame SWARP batch: where the warp puts it in the novel image, where
// it came from in the input view, the superpixel's median depth and its superpixel word
// (id and blend confidence, ViewData.h superpixelWord; the id is for the mask).

#include <cstdint>

namespace tessera::frame {

struct WarpVertex {
    float novel[2];
    float source[2];
    float depth;
    uint32_t id;
};
static_assert(sizeof(WarpVertex) == 24);

}  // namespace tessera::frame
