#include "tessera/vulkan/Transfer.h"

#include <cstring>

#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {
namespace {

// Whatever wrote the image or buffer before a blocking helper ran: the helpers stall
// anyway, so a full barrier costs nothing and cannot miss a writer.
constexpr StageAccess kAnyWork{VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                               VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT};
constexpr StageAccess kTransferRead{VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT};
constexpr StageAccess kTransferWrite{VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT};
constexpr StageAccess kHostRead{VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT};

VkBufferImageCopy wholeImageCopy(const Image& image, VkDeviceSize bufferOffset) {
    VkBufferImageCopy region{};
    region.bufferOffset = bufferOffset;
    region.imageSubresource = {image.desc.aspect, 0, 0, image.desc.layers};
    region.imageExtent = {image.desc.extent.width, image.desc.extent.height, 1};
    return region;
}

}  // namespace

VkDeviceSize imageByteSize(const ImageDesc& desc) {
    return VkDeviceSize(desc.extent.width) * desc.extent.height * desc.layers *
           formatTexelSize(desc.format);
}

void recordBufferUpload(VkCommandBuffer cmd, VkBuffer src, VkDeviceSize srcOffset, VkBuffer dst,
                        VkDeviceSize dstOffset, VkDeviceSize size, StageAccess dstUse) {
    // Earlier readers of dst (previous frames) finish before the copy overwrites it.
    bufferBarrier(cmd, dst, {dstUse.stage, 0}, kTransferWrite, dstOffset, size);
    const VkBufferCopy region{srcOffset, dstOffset, size};
    vkCmdCopyBuffer(cmd, src, dst, 1, &region);
    bufferBarrier(cmd, dst, kTransferWrite, dstUse, dstOffset, size);
}

void recordImageUpload(VkCommandBuffer cmd, VkBuffer src, VkDeviceSize srcOffset,
                       const Image& image, VkImageLayout oldLayout, VkImageLayout finalLayout) {
    imageBarrier(cmd, image.get(), image.desc.aspect, oldLayout,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, layoutUsage(oldLayout), kTransferWrite,
                 image.desc.layers);
    const VkBufferImageCopy region = wholeImageCopy(image, srcOffset);
    vkCmdCopyBufferToImage(cmd, src, image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    imageBarrier(cmd, image.get(), image.desc.aspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 finalLayout, kTransferWrite, layoutUsage(finalLayout), image.desc.layers);
}

void recordImageReadback(VkCommandBuffer cmd, const Image& image, VkImageLayout layout,
                         StageAccess lastUse, VkBuffer dst, VkDeviceSize dstOffset) {
    const VkImageAspectFlags aspect = image.desc.aspect;
    const uint32_t layers = image.desc.layers;
    imageBarrier(cmd, image.get(), aspect, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, lastUse,
                 kTransferRead, layers);
    const VkBufferImageCopy region = wholeImageCopy(image, dstOffset);
    vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, 1, &region);
    bufferBarrier(cmd, dst, kTransferWrite, kHostRead);
    imageBarrier(cmd, image.get(), aspect, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout,
                 kTransferRead, layoutUsage(layout), layers);
}

Status uploadBufferNow(Device& device, const Buffer& dst, VkDeviceSize dstOffset,
                       std::span<const std::byte> data, StageAccess dstUse) {
    if (data.empty()) return {};
    if (dstOffset > dst.size || data.size() > dst.size - dstOffset)
        return makeError("upload of {} bytes at {} overruns a buffer of {} bytes", data.size(),
                         dstOffset, dst.size);
    TESSERA_TRY(Buffer staging, createBuffer(device, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                             MemoryUsage::Upload, "upload staging"));
    std::memcpy(staging.mapped(), data.data(), data.size());
    TESSERA_CHECK(flushMapped(device, staging.allocation));
    return submitOnce(device, [&](VkCommandBuffer cmd) -> Status {
        recordBufferUpload(cmd, staging.get(), 0, dst.get(), dstOffset, data.size(), dstUse);
        return {};
    });
}

Status uploadImageNow(Device& device, const Image& image, std::span<const std::byte> texels,
                      VkImageLayout oldLayout, VkImageLayout finalLayout) {
    const VkDeviceSize size = imageByteSize(image.desc);
    if (size == 0 || texels.size() != size)
        return makeError("image upload of {} bytes, the {}x{} image needs {}", texels.size(),
                         image.desc.extent.width, image.desc.extent.height, size);
    TESSERA_TRY(Buffer staging, createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                             MemoryUsage::Upload, "image upload staging"));
    std::memcpy(staging.mapped(), texels.data(), texels.size());
    TESSERA_CHECK(flushMapped(device, staging.allocation));
    return submitOnce(device, [&](VkCommandBuffer cmd) -> Status {
        recordImageUpload(cmd, staging.get(), 0, image, oldLayout, finalLayout);
        return {};
    });
}

Result<std::vector<uint8_t>> readbackImage(Device& device, const Image& image,
                                           VkImageLayout layout) {
    const VkDeviceSize size = imageByteSize(image.desc);
    if (size == 0) return makeError("readback of an image in an unsupported format");
    TESSERA_TRY(Buffer staging, createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                             MemoryUsage::Readback, "image readback"));
    TESSERA_CHECK(submitOnce(device, [&](VkCommandBuffer cmd) -> Status {
        recordImageReadback(cmd, image, layout, kAnyWork, staging.get(), 0);
        return {};
    }));
    TESSERA_CHECK(invalidateMapped(device, staging.allocation));
    const auto* bytes = static_cast<const uint8_t*>(staging.mapped());
    return std::vector<uint8_t>(bytes, bytes + size);
}

Result<std::vector<uint8_t>> readbackBuffer(Device& device, const Buffer& buffer,
                                            VkDeviceSize offset, VkDeviceSize size) {
    if (size == 0 || offset > buffer.size || size > buffer.size - offset)
        return makeError("readback of {} bytes at {} from a buffer of {} bytes", size, offset,
                         buffer.size);
    TESSERA_TRY(Buffer staging, createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                             MemoryUsage::Readback, "buffer readback"));
    TESSERA_CHECK(submitOnce(device, [&](VkCommandBuffer cmd) -> Status {
        bufferBarrier(cmd, buffer.get(), kAnyWork, kTransferRead, offset, size);
        const VkBufferCopy region{offset, 0, size};
        vkCmdCopyBuffer(cmd, buffer.get(), staging.get(), 1, &region);
        bufferBarrier(cmd, staging.get(), kTransferWrite, kHostRead);
        return {};
    }));
    TESSERA_CHECK(invalidateMapped(device, staging.allocation));
    const auto* bytes = static_cast<const uint8_t*>(staging.mapped());
    return std::vector<uint8_t>(bytes, bytes + size);
}

}  // namespace tessera::vk
