#include "tessera/shell/WindowedGpu.h"

namespace tessera::shell {

Result<WindowedGpu> WindowedGpu::open(const std::string& title, std::pair<int, int> size,
                                      GpuContextOptions options) {
    TESSERA_TRY(auto extensions, vk::windowInstanceExtensions());
    options.instanceExtensions.insert(options.instanceExtensions.end(), extensions.begin(),
                                      extensions.end());
    vk::WindowOptions windowOptions;
    windowOptions.title = title;
    windowOptions.width = size.first;
    windowOptions.height = size.second;
    WindowedGpu gpu;
    TESSERA_TRY(gpu.window, vk::Window::create(windowOptions));
    TESSERA_TRY(gpu.instance, createInstance(options));
    TESSERA_TRY(auto surface, gpu.window->createSurface(gpu.instance.handle()));
    gpu.surface.emplace(std::move(surface));
    TESSERA_TRY(gpu.device, createDevice(gpu.instance, options, gpu.surface->get()));
    return gpu;
}

}  // namespace tessera::shell
