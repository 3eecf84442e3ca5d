#pragma once
// Renders one view of a synthetic scene: an anti-aliased colour image (a fixed stratified
// sub-pixel pattern, so the result does not depend on threads), and, from the ray through
// each pixel centre, the exact camera-z depth (0 for sky) and the surface class.

#include <cstdint>
#include <vector>

#include "synth/SynthScene.h"
#include "tessera/ibr/Camera.h"

namespace tessera::synth {

struct ViewRender {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;      // sRGB, row-major, 3 bytes per pixel
    std::vector<float> depth;      // camera z; 0 where the pixel centre sees sky
    std::vector<uint8_t> classes;  // SurfaceClass per pixel
};

// The sub-pixel offsets in [0, 1)^2 used for `samples` samples per pixel: a regular grid of
// ceil(sqrt(n)) columns, filled row by row.
std::vector<std::pair<float, float>> stratifiedPattern(int samples);

// Uses TBB over rows; the caller bounds the thread count (tbb::global_control).
ViewRender renderView(const SynthScene& scene, const ibr::Camera& camera, int samples);

// The primary ray through a pixel position (COLMAP convention: pixel centres at +0.5).
Ray cameraRay(const ibr::Camera& camera, double px, double py);

}  // namespace tessera::synth
