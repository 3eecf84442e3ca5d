#pragma once
// The cameras tessera-view renders: a view's or held-out camera by name, and the built-in
// walkthroughs through the renderer's input views.

#include <optional>
#include <string>
#include <utility>

#include "tessera/core/Result.h"
#include "tessera/ibr/CameraPath.h"
#include "tessera/renderer/Renderer.h"

namespace tessera::app {

std::vector<ibr::PathView> pathViews(const renderer::Renderer& renderer);

// The camera of input or held-out view `name`, resized to `size` when given. The error
// lists the names there are.
Result<ibr::Camera> cameraOf(const renderer::Renderer& renderer, const std::string& name,
                             std::optional<std::pair<int, int>> size);

// "default" (or empty) and "free" name the built-in paths; anything else is a JSON file,
// loaded by the caller before the GPU starts (see loadPathFile).
bool isBuiltinPath(const std::string& option);
Result<ibr::CameraPath> builtinPath(const renderer::Renderer& renderer, const std::string& option);

}  // namespace tessera::app
