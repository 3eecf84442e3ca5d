#include "tessera/ui/CameraResolution.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

namespace tessera::ui {

bool cameraMoved(const ibr::Camera& before, const ibr::Camera& now) {
    // A still camera gives the same pose to rounding: a relative tolerance for the position
    // (absolute near the origin), an absolute one for the rotation matrix.
    const Eigen::Vector3d a = before.centre(), b = now.centre();
    const bool samePosition = (a - b).norm() <= 1e-9 * std::max({1.0, a.norm(), b.norm()});
    const bool sameRotation = (before.rotation() - now.rotation()).norm() <= 1e-9;
    const ibr::Intrinsics& p = before.intrinsics();
    const ibr::Intrinsics& q = now.intrinsics();
    const bool sameImage = p.width == q.width && p.height == q.height && p.fx == q.fx && p.fy == q.fy;
    return !(samePosition && sameRotation && sameImage);
}

CameraResolution::CameraResolution(double targetFps, bool enabled, DynamicResolutionOptions options)
    : m_controller([&] {
          if (targetFps > 0) options.targetMs = 1000.0 / targetFps;
          return options;
      }(), enabled),
      m_targetFps(targetFps) {}

bool CameraResolution::beginFrame(const ibr::Camera& full, double previousFrameMs) {
    // The frame before took previousFrameMs at the scale it had; did the camera move since?
    const bool moved = !m_last || cameraMoved(*m_last, full);
    m_last = full;
    const double before = m_controller.scale();
    if (previousFrameMs >= 0) m_controller.update(previousFrameMs, moved);
    return m_controller.scale() != before;
}

RenderSize CameraResolution::renderSize(int width, int height) const {
    return {DynamicResolution::scaled(width, scale()), DynamicResolution::scaled(height, scale())};
}

std::string CameraResolution::describe(int fullWidth, int fullHeight) const {
    return fmt::format("{:.0f}% of {}x{}, frames took {:.1f} ms (target {:.1f}){}", 100 * scale(), fullWidth,
                       fullHeight, m_controller.smoothedMs(), 1000.0 / m_targetFps,
                       refining() ? ", camera still: refining" : "");
}

std::string resolutionText(bool enabled, double scale, bool refining, double targetFps, int renderWidth,
                           int renderHeight) {
    char text[160];
    if (enabled)
        std::snprintf(text, sizeof(text), "resolution %.0f%% (%dx%d), %s %.0f FPS", 100 * scale, renderWidth,
                      renderHeight, refining ? "still: refining; target" : "holding", targetFps);
    else
        std::snprintf(text, sizeof(text), "resolution 100%% (%dx%d)", renderWidth, renderHeight);
    return text;
}

}  // namespace tessera::ui
