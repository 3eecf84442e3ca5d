#pragma once
// A view's depth in its own camera, coarse: what the blend's visibility test asks of a view
// ("does this view see past that point?", ibr::seesPast, shaders/Blend.glsl). Per block of
// kViewDepthBlock x kViewDepthBlock pixels, the nearest depth (camera z) of the superpixels
// there, each at its PLAN plane where it has one, else at its fronto-parallel depth (what
// the view draws it with matters less than where the bake put it: the plane is the better
// estimate of the two); -1 where no superpixel in the block has depth. The nearest, so that
// a block a depth edge crosses sees past a point only if all of it does.

#include <cstdint>
#include <vector>

#include "tessera/ibr/Camera.h"

namespace tessera::frame {

struct SuperpixelDraw;

inline constexpr uint32_t kViewDepthBlock = 4;

struct ViewDepthImage {
    uint32_t width = 0, height = 0;
    std::vector<float> nearest;  // row-major
};

ViewDepthImage viewDepthImage(const ibr::Camera& camera, uint32_t width, uint32_t height,
                              const std::vector<uint32_t>& labelIds,
                              const std::vector<SuperpixelDraw>& draws);

}  // namespace tessera::frame
