#pragma once
// The Vulkan instance and device of a tessera-view run, headless or for a window surface,
// and the renderer opened on them.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Instance.h"

namespace tessera::app {

// How the renderer is made: Renderer::open in the program, a stand-in in tests.
using RendererFactory = std::function<Result<std::unique_ptr<renderer::Renderer>>(
    vk::Device&, const std::filesystem::path&, const renderer::RendererOptions&)>;

struct GpuContextOptions {
    std::optional<uint32_t> deviceIndex;
    bool validation = false;
    std::vector<std::string> instanceExtensions;  // the window's surface extensions
};

Result<vk::Instance> createInstance(const GpuContextOptions& options);
// When validation is on: one line with the counts, and each message (tests read them).
void reportValidation(const vk::Instance& instance);

// surface: VK_NULL_HANDLE for headless rendering.
Result<std::unique_ptr<vk::Device>> createDevice(const vk::Instance& instance,
                                                 const GpuContextOptions& options,
                                                 VkSurfaceKHR surface);

struct ViewerOptions;

// Says how many layers each frame draws when --layers was left at auto, and why (the turn
// between the capture's neighbouring cameras): a frame costs about that many passes.
void reportLayerCount(const ViewerOptions& o, const renderer::Renderer& renderer);

// The instance, device and renderer of a run without a window (frames, eval, bench), opened
// from the viewer's options and closed in order.
struct HeadlessGpu {
    vk::Instance instance;
    std::unique_ptr<vk::Device> device;
    std::unique_ptr<renderer::Renderer> renderer;

    static Result<HeadlessGpu> open(const ViewerOptions& o, const RendererFactory& factory);
    // Waits for the device, destroys the renderer and the device, then reports validation
    // (so the counts include teardown). What the caller made on the device must be gone.
    Status close();
};

}  // namespace tessera::app
