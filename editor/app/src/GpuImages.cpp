#include "GpuImages.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"

namespace tessera::edit {

namespace {
constexpr VkImageAspectFlags kColour = VK_IMAGE_ASPECT_COLOR_BIT;
}

Status uploadPicture(vk::Device& device, std::span<const uint8_t> rgba, int width, int height, GpuPicture& replace) {
    if (width <= 0 || height <= 0 || rgba.size() < size_t(width) * size_t(height) * 4)
        return makeError("picture {}x{} has {} bytes", width, height, rgba.size());
    if (replace.valid()) TESSERA_CHECK(device.waitIdle());  // frames in flight may blit it
    const VkDeviceSize bytes = VkDeviceSize(width) * VkDeviceSize(height) * 4;
    TESSERA_TRY(auto staging, vk::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                               vk::MemoryUsage::Upload, "editor picture staging"));
    std::memcpy(staging.mapped(), rgba.data(), bytes);
    TESSERA_CHECK(vk::flushMapped(device, staging.allocation));
    vk::ImageDesc desc;
    desc.extent = {uint32_t(width), uint32_t(height)};
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    TESSERA_TRY(auto image, vk::createImage(device, desc, "editor picture"));
    TESSERA_CHECK(vk::submitOnce(device, [&](VkCommandBuffer cmd) -> Status {
        vk::transitionImage(cmd, image.get(), kColour, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {kColour, 0, 0, 1};
        copy.imageExtent = {uint32_t(width), uint32_t(height), 1};
        vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        vk::transitionImage(cmd, image.get(), kColour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        return {};
    }));
    replace.image = std::move(image);
    replace.width = width;
    replace.height = height;
    return {};
}

Status Canvas::record(vk::Device& device, VkCommandBuffer cmd, VkExtent2D extent, std::span<const Blit> blits) {
    if (!m_image.get() || m_image.desc.extent.width != extent.width || m_image.desc.extent.height != extent.height) {
        if (m_image.get()) TESSERA_CHECK(device.waitIdle());
        vk::ImageDesc desc;
        desc.extent = extent;
        desc.format = VK_FORMAT_R8G8B8A8_UNORM;
        desc.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
        TESSERA_TRY(m_image, vk::createImage(device, desc, "editor canvas"));
    }
    // The previous frame's blit out of the canvas (TRANSFER) must finish before it is cleared.
    vk::imageBarrier(cmd, m_image.get(), kColour, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, 0},
                     {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
    const VkClearColorValue background{{0.10f, 0.10f, 0.11f, 1.0f}};
    const VkImageSubresourceRange range{kColour, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, m_image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &background, 1, &range);
    vk::memoryBarrier(cmd, {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT},
                      {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
    for (const Blit& b : blits) {
        if (!b.source || b.width <= 0 || b.height <= 0) continue;
        const float tw = b.target.x1 - b.target.x0, th = b.target.y1 - b.target.y0;
        if (tw <= 0 || th <= 0) continue;
        // The visible part: target ∩ clip ∩ canvas, in whole pixels, and the matching source part.
        const float x0 = std::max({b.target.x0, b.clip.x0, 0.0f}), y0 = std::max({b.target.y0, b.clip.y0, 0.0f});
        const float x1 = std::min({b.target.x1, b.clip.x1, float(extent.width)});
        const float y1 = std::min({b.target.y1, b.clip.y1, float(extent.height)});
        const int dx0 = int(std::ceil(x0)), dy0 = int(std::ceil(y0)), dx1 = int(std::floor(x1)), dy1 = int(std::floor(y1));
        if (dx1 <= dx0 || dy1 <= dy0) continue;
        const auto sx = [&](int x) { return std::clamp(int(std::lround((x - b.target.x0) / tw * b.width)), 0, b.width); };
        const auto sy = [&](int y) { return std::clamp(int(std::lround((y - b.target.y0) / th * b.height)), 0, b.height); };
        VkImageBlit blit{};
        blit.srcSubresource = {kColour, 0, 0, 1};
        blit.dstSubresource = {kColour, 0, 0, 1};
        blit.srcOffsets[0] = {sx(dx0), sy(dy0), 0};
        blit.srcOffsets[1] = {sx(dx1), sy(dy1), 1};
        if (blit.srcOffsets[1].x <= blit.srcOffsets[0].x || blit.srcOffsets[1].y <= blit.srcOffsets[0].y) continue;
        blit.dstOffsets[0] = {dx0, dy0, 0};
        blit.dstOffsets[1] = {dx1, dy1, 1};
        if (b.sourceIsShaderRead)
            vk::transitionImage(cmd, b.source, kColour, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        vkCmdBlitImage(cmd, b.source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m_image.get(),
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, b.filter);
        if (b.sourceIsShaderRead)
            vk::transitionImage(cmd, b.source, kColour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        // Blits may overlap (windows over windows): each write after the one before.
        vk::memoryBarrier(cmd, {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT},
                          {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
    }
    vk::transitionImage(cmd, m_image.get(), kColour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    return {};
}

}  // namespace tessera::edit
