#pragma once
// Headless rendering: numbered PNG frames of a camera path (or one camera) with a progress
// bar, and an MP4 when asked. No window system involved.

#include <optional>

#include "ViewerOptions.h"
#include "tessera/app/RendererFactory.h"
#include "tessera/ibr/CameraPath.h"

namespace tessera::app {

// `path`: the --path file, already loaded (empty for the built-in paths and --camera-of).
Status runHeadless(const ViewerOptions& options, const RendererFactory& factory,
                   const std::optional<ibr::CameraPath>& path);

}  // namespace tessera::app
