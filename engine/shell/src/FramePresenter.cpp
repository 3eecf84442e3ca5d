#include "tessera/shell/FramePresenter.h"

#include <array>

#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/RenderPass.h"

namespace tessera::shell {

Result<FramePresenter> FramePresenter::create(vk::Device& device, const vk::Swapchain& swapchain) {
    FramePresenter presenter;
    presenter.m_device = &device;
    vk::RenderPassDesc desc;
    desc.colourFormat = swapchain.format();
    desc.colourLoad = VK_ATTACHMENT_LOAD_OP_LOAD;
    desc.colourInitialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    desc.colourFinalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    TESSERA_TRY(presenter.m_pass, vk::createRenderPass(device, desc, "viewer UI pass"));
    TESSERA_CHECK(presenter.rebuild(swapchain));
    return presenter;
}

Status FramePresenter::rebuild(const vk::Swapchain& swapchain) {
    m_framebuffers.clear();
    for (uint32_t i = 0; i < swapchain.imageCount(); ++i) {
        const std::array<VkImageView, 1> views{swapchain.view(i)};
        TESSERA_TRY(auto fb, vk::createFramebuffer(*m_device, m_pass.get(), views, swapchain.extent(),
                                                   "viewer UI framebuffer"));
        m_framebuffers.push_back(std::move(fb));
    }
    return {};
}

void FramePresenter::beginFrame(VkCommandBuffer cmd, const vk::Swapchain& swapchain, uint32_t index,
                                VkImage source, VkExtent2D sourceExtent) {
    const VkImageAspectFlags colour = VK_IMAGE_ASPECT_COLOR_BIT;
    const VkImage target = swapchain.image(index);
    vk::transitionImage(cmd, source, colour, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    // The acquire semaphore is waited on at COLOR_ATTACHMENT_OUTPUT and TRANSFER: this
    // barrier chains after that wait.
    vk::imageBarrier(cmd, target, colour, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, 0},
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
    VkImageBlit blit{};
    blit.srcSubresource = {colour, 0, 0, 1};
    blit.dstSubresource = {colour, 0, 0, 1};
    blit.srcOffsets[1] = {static_cast<int32_t>(sourceExtent.width), static_cast<int32_t>(sourceExtent.height), 1};
    blit.dstOffsets[1] = {static_cast<int32_t>(swapchain.extent().width),
                          static_cast<int32_t>(swapchain.extent().height), 1};
    vkCmdBlitImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
    vk::transitionImage(cmd, source, colour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    // The pass starts in COLOR_ATTACHMENT_OPTIMAL: this barrier, not the pass's external
    // dependency (which does not cover transfer writes), orders the blit before the UI.
    vk::imageBarrier(cmd, target, colour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT},
                     {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});

    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = m_pass.get();
    begin.framebuffer = m_framebuffers[index].get();
    begin.renderArea = {{0, 0}, swapchain.extent()};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
}

void FramePresenter::endFrame(VkCommandBuffer cmd) { vkCmdEndRenderPass(cmd); }

Status FramePresenter::recordScreenshot(VkCommandBuffer cmd, const vk::Swapchain& swapchain, uint32_t index) {
    const VkExtent2D extent = swapchain.extent();
    const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
    if (!m_readback.get() || m_readback.size < bytes) {
        TESSERA_TRY(m_readback, vk::createBuffer(*m_device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                 vk::MemoryUsage::Readback, "screenshot readback"));
    }
    m_readbackExtent = extent;
    m_readbackFormat = swapchain.format();
    const VkImage image = swapchain.image(index);
    const VkImageAspectFlags colour = VK_IMAGE_ASPECT_COLOR_BIT;
    vk::imageBarrier(cmd, image, colour, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT},
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT});
    VkBufferImageCopy copy{};
    copy.imageSubresource = {colour, 0, 0, 1};
    copy.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m_readback.get(), 1, &copy);
    vk::imageBarrier(cmd, image, colour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, 0}, {VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0});
    vk::bufferBarrier(cmd, m_readback.get(), {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT},
                      {VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT});
    return {};
}

Result<std::vector<uint8_t>> FramePresenter::screenshotPixels() {
    if (!m_readback.get()) return makeError("no screenshot was recorded");
    TESSERA_CHECK(vk::invalidateMapped(*m_device, m_readback.allocation));
    const size_t bytes = size_t{m_readbackExtent.width} * m_readbackExtent.height * 4;
    const auto* mapped = static_cast<const uint8_t*>(m_readback.mapped());
    std::vector<uint8_t> pixels(mapped, mapped + bytes);
    const bool bgra = m_readbackFormat == VK_FORMAT_B8G8R8A8_UNORM || m_readbackFormat == VK_FORMAT_B8G8R8A8_SRGB;
    for (size_t i = 0; i < bytes; i += 4) {
        if (bgra) std::swap(pixels[i], pixels[i + 2]);
        pixels[i + 3] = 255;  // the window is opaque whatever alpha the UI left
    }
    return pixels;
}

}  // namespace tessera::shell
