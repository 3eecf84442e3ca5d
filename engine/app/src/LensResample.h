#pragma once
// A held-out photo taken through a lens with distortion is scored as it is, in its own
// frame: the render is made with a pinhole camera whose frame holds all of the photo,
// undistorted, and is resampled (bicubic) onto the photo's pixels through the lens.

#include <optional>
#include <vector>

#include "tessera/eval/Image.h"
#include "tessera/renderer/Renderer.h"

namespace tessera::app {

class LensResample {
public:
    // For a test camera with a lens (TestCamera::lens not a pinhole); nothing when the
    // lens cannot be inverted over the photo's border.
    static std::optional<LensResample> create(const renderer::TestCamera& test);

    // The pinhole camera to render: the test camera's pose, the photo's focal lengths, a
    // frame that holds all of the photo.
    const ibr::Camera& renderCamera() const { return m_camera; }
    // A render of renderCamera() (at its size) on the photo's pixels.
    eval::Image toPhoto(const eval::Image& render) const;

private:
    ibr::Camera m_camera;
    int m_width = 0, m_height = 0;       // the photo's
    std::vector<float> m_x, m_y;         // per photo pixel, where it is in the render
};

}  // namespace tessera::app
