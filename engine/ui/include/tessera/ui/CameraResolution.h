#pragma once
// Dynamic resolution in a window's frame loop, shared by tessera-view's window and
// tessera-edit's novel view: the glue around DynamicResolution (the controller) that both
// need. Before each frame the loop hands over the frame's camera at full size (the window's,
// or the novel view's area) and how long the frame before took; the camera-moved signal is
// that camera against the previous one (position, orientation, size, focal length); the
// frame is then rendered at renderSize() and upscaled to the full size by the caller.

#include <optional>
#include <string>

#include "tessera/ibr/Camera.h"
#include "tessera/ui/DynamicResolution.h"

namespace tessera::ui {

// Whether the camera moved between two frames, as dynamic resolution sees it.
bool cameraMoved(const ibr::Camera& before, const ibr::Camera& now);

struct RenderSize {
    int width = 0, height = 0;
    bool operator==(const RenderSize&) const = default;
};

class CameraResolution {
public:
    // `targetFps`: the rate to hold (--target-fps); disabled, every frame is at full size.
    CameraResolution(double targetFps, bool enabled, DynamicResolutionOptions options = {});

    // Before each frame: `full` is this frame's camera at full size (a loop that decides
    // before its camera moves gives the last frame's: the signal is then a frame late),
    // `previousFrameMs` how long the frame before took (negative: nothing measured yet, e.g.
    // the first frame).
    // Returns whether the scale changed: the render targets change size, so the caller lets
    // the frames in flight finish before it records the next one.
    bool beginFrame(const ibr::Camera& full, double previousFrameMs);

    // The size to render at: `width` x `height` at the current scale.
    RenderSize renderSize(int width, int height) const;
    double scale() const { return m_controller.scale(); }
    bool enabled() const { return m_controller.enabled(); }
    bool refining() const { return m_controller.refining(); }
    double targetFps() const { return m_targetFps; }
    const DynamicResolution& controller() const { return m_controller; }

    // For the log when the scale changed: "50% of 1280x720, frames took 41.2 ms (target
    // 33.3), camera still: refining" (the full size given).
    std::string describe(int fullWidth, int fullHeight) const;

private:
    DynamicResolution m_controller;
    double m_targetFps;
    std::optional<ibr::Camera> m_last;
};

// The panels' line: "resolution 50% (640x360), holding 30 FPS" (with the camera still:
// "..., still: refining; target 30 FPS"), or "resolution 100% (1280x720)" when off.
std::string resolutionText(bool enabled, double scale, bool refining, double targetFps, int renderWidth,
                           int renderHeight);

}  // namespace tessera::ui
