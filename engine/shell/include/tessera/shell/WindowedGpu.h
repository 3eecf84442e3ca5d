#pragma once
// A window and the instance, surface and device that present to it: what tessera-view's
// window and tessera-edit open first. Members are destroyed in reverse order (device,
// surface, instance, window).

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "tessera/shell/GpuContext.h"
#include "tessera/vulkan/window/Window.h"

namespace tessera::shell {

struct WindowedGpu {
    std::unique_ptr<vk::Window> window;
    vk::Instance instance;
    std::optional<vk::Surface> surface;
    std::unique_ptr<vk::Device> device;

    // options.instanceExtensions gets the window's surface extensions added.
    static Result<WindowedGpu> open(const std::string& title, std::pair<int, int> size,
                                    GpuContextOptions options);
};

}  // namespace tessera::shell
