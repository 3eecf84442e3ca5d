#pragma once
// Puts a rendered frame on a swapchain image: blits the renderer's output into it, then
// opens a render pass that keeps those pixels (LOAD) for the UI to draw over, and can copy
// the finished image out for a screenshot.

#include <vulkan/vulkan.h>

#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Owned.h"
#include "tessera/vulkan/window/Swapchain.h"

namespace tessera::shell {

class FramePresenter {
public:
    static Result<FramePresenter> create(vk::Device& device, const vk::Swapchain& swapchain);
    // After the swapchain was re-created (the caller waited for its frames).
    Status rebuild(const vk::Swapchain& swapchain);

    // The pass ImGui draws in (initial layout COLOR_ATTACHMENT, final PRESENT_SRC).
    VkRenderPass renderPass() const { return m_pass.get(); }

    // Records: source (SHADER_READ_ONLY, size sourceExtent) blitted to swapchain image
    // `index`; source returned to SHADER_READ_ONLY. Then begins the UI pass on the image.
    void beginFrame(VkCommandBuffer cmd, const vk::Swapchain& swapchain, uint32_t index,
                    VkImage source, VkExtent2D sourceExtent);
    void endFrame(VkCommandBuffer cmd);

    // Records a copy of swapchain image `index` (after endFrame) into a readback buffer;
    // read it with screenshotPixels() once the frame's fence signalled.
    Status recordScreenshot(VkCommandBuffer cmd, const vk::Swapchain& swapchain, uint32_t index);
    // RGBA8 rows top to bottom (BGRA swapchains swizzled).
    Result<std::vector<uint8_t>> screenshotPixels();

private:
    vk::Device* m_device = nullptr;
    vk::Owned<VkRenderPass> m_pass;
    std::vector<vk::Owned<VkFramebuffer>> m_framebuffers;
    vk::Buffer m_readback;
    VkExtent2D m_readbackExtent{};
    VkFormat m_readbackFormat = VK_FORMAT_UNDEFINED;
};

}  // namespace tessera::shell
