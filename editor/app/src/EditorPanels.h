#pragma once
// tessera-edit's ImGui panels: views browser, input view with the label overlay, superpixel
// inspector, novel view, statistics, package (open / save / export) and camera path. They
// change EditorState and say where the window must put pictures (the GPU side draws them,
// GpuImages.h), what was clicked in the novel view, and where their widgets are (named, for
// --replay). Shortcuts (not while typing): B brush on/off; 1 / 2 / 3 set the pinned
// superpixel to FPLAN / PLAN / SWARP, or with the brush on choose the brush's label;
// Ctrl+Z / Ctrl+Y undo / redo.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "EditorState.h"
#include "GpuImages.h"
#include "Replay.h"

namespace tessera::edit {

struct PictureRequest {
    enum class Kind { Overlay, Thumbnail, Novel } kind = Kind::Overlay;
    uint32_t view = 0;
    ScreenRect rect, clip;
};

struct PanelOutput {
    std::vector<PictureRequest> pictures;
    // The novel view's area on screen (its render size) and what happened over it.
    ScreenRect novelRect;
    bool novelHovered = false;
    std::optional<Eigen::Vector2d> novelClick;  // pixel in the novel view's image
    bool quit = false;
    bool pathPreviewStarted = false;
    // Where the named widgets and the images were drawn (a replay aims at them).
    ScreenTargets targets;
};

struct PanelInput {
    const renderer::FrameStats* stats = nullptr;
    float windowWidth = 0, windowHeight = 0;
    int novelWidth = 0, novelHeight = 0;  // the novel view's size (its picks are in these pixels)
    // Dynamic resolution: the size the last novel frame was rendered at (a scale of the
    // view's size, upscaled onto it), the scale and the rate it holds.
    int renderWidth = 0, renderHeight = 0;
    double resolutionScale = 1;
    bool dynamicResolution = false;
    bool refining = false;  // the camera stopped: refining to full resolution
    double targetFps = 0;
};

PanelOutput drawPanels(EditorState& state, const PanelInput& input);

// The overlay's superpixel colours for the current settings.
std::vector<std::optional<editor::Rgb>> overlayColours(const EditorState& state, const editor::ViewData& view,
                                                       uint32_t viewIndex);

}  // namespace tessera::edit
