#include "SceneCameras.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace tessera::app {

std::vector<ibr::PathView> pathViews(const renderer::Renderer& renderer) {
    std::vector<ibr::PathView> views;
    for (const renderer::ViewInfo& v : renderer.views()) views.push_back({v.name, v.camera});
    return views;
}

Result<ibr::Camera> cameraOf(const renderer::Renderer& renderer, const std::string& name,
                             std::optional<std::pair<int, int>> size) {
    std::optional<ibr::Camera> found;
    std::vector<std::string> names;
    for (const renderer::ViewInfo& v : renderer.views()) {
        if (v.name == name) found = v.camera;
        names.push_back(v.name);
    }
    for (const renderer::TestCamera& t : renderer.testCameras()) {
        if (!found && t.name == name) found = t.camera;
        names.push_back(t.name + " (held out)");
    }
    if (!found)
        return makeError("--camera-of: no input or held-out view named '{}' (there are: {})", name,
                         fmt::join(names, ", "));
    if (!size) return *found;
    const ibr::Intrinsics scaled = found->intrinsics().scaled(size->first, size->second);
    return ibr::Camera(scaled, found->rotation(), found->translation());
}

bool isBuiltinPath(const std::string& option) {
    return option.empty() || option == "default" || option == "free";
}

Result<ibr::CameraPath> builtinPath(const renderer::Renderer& renderer, const std::string& option) {
    if (option == "free") return ibr::freeViewpointPath(pathViews(renderer));
    return ibr::defaultPath(pathViews(renderer));
}

}  // namespace tessera::app
