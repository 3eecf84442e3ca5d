#pragma once
// Renders one view of a synthetic scene: an anti-aliased colour image (a fixed stratified
// sub-pixel pattern, so the result does not depend on threads), and, from the ray through
// each pixel centre, the exact camera-z depth (0 for sky) and the surface class.

#include <cstdint>
#include <optional>
#include <vector>

#include "synth/SynthScene.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Lens.h"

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

// Uses TBB over rows; the caller bounds the thread count (tbb::global_control). The photo is
// taken through `lens`: each pixel's rays are undistorted first.
ViewRender renderView(const SynthScene& scene, const ibr::Camera& camera, int samples, const ibr::Lens& lens = {});

// The primary ray through a pixel position (COLMAP convention: pixel centres at +0.5).
Ray cameraRay(const ibr::Camera& camera, double px, double py);
// The same in a photo taken through `lens`.
Ray cameraRay(const ibr::Camera& camera, const ibr::Lens& lens, double px, double py);
// Where a world point lands in a photo taken through `lens`; nothing behind the camera.
std::optional<Eigen::Vector2d> projectThroughLens(const ibr::Camera& camera, const ibr::Lens& lens,
                                                  const Eigen::Vector3d& world);

}  // namespace tessera::synth
