#pragma once
// The GPU of a tessera-view run: the renderer opened from the viewer's options, and the
// instance, device and renderer of a run without a window (frames, eval, bench).

#include <memory>

#include "tessera/app/RendererFactory.h"
#include "tessera/core/Result.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Instance.h"

namespace tessera::app {

struct ViewerOptions;

// The renderer's budgets, layer count, coverage weight and warp solve from the options.
renderer::RendererOptions rendererOptions(const ViewerOptions& o);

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
