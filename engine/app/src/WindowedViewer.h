#pragma once
// The windowed viewer: GLFW window + swapchain, the renderer's frame blitted to it, the
// ImGui debug panel over it, free navigation and camera-path record/save/load/play; and
// --screenshot, which renders a few frames with the panel open, saves the last, and exits.

#include "ViewerOptions.h"
#include "tessera/app/RendererFactory.h"

namespace tessera::app {

Status runWindowed(const ViewerOptions& options, const RendererFactory& factory);

}  // namespace tessera::app
