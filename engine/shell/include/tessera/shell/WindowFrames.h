#pragma once
// The frame loop of a window, shared by tessera-view's window and tessera-edit: the
// swapchain, the frame ring with its image-acquired semaphores, the presenter (blits a
// rendered image into the swapchain image, the UI on top) and the ImGui layer, and the steps
// of a frame around them: begin (acquire), recordPresent, optional recordScreenshot, submit
// (and present), then recreateIfNeeded (the swapchain went out of date, the window resized).
// Members are destroyed in reverse order: the UI first, the swapchain last.

#include <memory>
#include <optional>
#include <vector>

#include "tessera/shell/FramePresenter.h"
#include "tessera/shell/WindowedGpu.h"
#include "tessera/core/Result.h"
#include "tessera/ui/ImGuiLayer.h"
#include "tessera/vulkan/FrameRing.h"
#include "tessera/vulkan/window/Swapchain.h"

namespace tessera::shell {

// One frame in the making. Without `image` (the swapchain was out of date) only submit it.
struct WindowFrame {
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // recording: the renderer's and the UI's commands
    uint32_t slot = 0;                     // the frame ring's slot
    std::optional<uint32_t> image;
    VkExtent2D extent{};  // the swapchain's
    bool recreate = false;
};

class WindowFrames {
public:
    static Result<std::unique_ptr<WindowFrames>> create(WindowedGpu& gpu);

    // The next frame slot (waits for its last use) and a swapchain image.
    Result<WindowFrame> begin();
    // Records `source` (SHADER_READ_ONLY, sourceExtent) blitted into the frame's image and
    // the UI built since ui().beginFrame() drawn over it. Needs an image.
    void recordPresent(const WindowFrame& f, VkImage source, VkExtent2D sourceExtent);
    // Records a copy of the finished image; screenshotPixels() after waitAll(). Needs an image.
    Status recordScreenshot(const WindowFrame& f);
    // Submits the frame (waiting for its image, signalling its presentation) and presents it;
    // a frame without an image only cycles its slot's fence.
    Status submit(WindowFrame& f);
    // Re-creates the swapchain if the frame found it out of date or the window resized (and
    // the window is not minimised).
    Status recreateIfNeeded(const WindowFrame& f);
    Status waitAll() { return m_frames->waitAll(); }
    Result<std::vector<uint8_t>> screenshotPixels() { return m_presenter->screenshotPixels(); }

    ui::ImGuiLayer& ui() { return *m_ui; }
    VkExtent2D extent() const { return m_swapchain->extent(); }

private:
    WindowedGpu* m_gpu = nullptr;
    std::optional<vk::Swapchain> m_swapchain;
    std::optional<vk::FrameRing> m_frames;
    std::optional<FramePresenter> m_presenter;
    std::vector<vk::Owned<VkSemaphore>> m_acquired;  // per frame slot
    std::unique_ptr<ui::ImGuiLayer> m_ui;
};

}  // namespace tessera::shell
