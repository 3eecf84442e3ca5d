#pragma once
// Copies between host and GPU: recorded copies with the barriers they need, the blocking
// helpers used at load time and by tests, and readback of images and buffers.

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Memory.h"

namespace tessera::vk {

class Device;

// Records a copy from `src` (a staging buffer) into dst, ordered after dstUse's earlier
// accesses of dst and visible to dstUse's later ones.
void recordBufferUpload(VkCommandBuffer cmd, VkBuffer src, VkDeviceSize srcOffset, VkBuffer dst,
                        VkDeviceSize dstOffset, VkDeviceSize size, StageAccess dstUse);

// Records a copy of tightly packed texels from `src` into every layer of image, moving it
// from oldLayout to finalLayout.
void recordImageUpload(VkCommandBuffer cmd, VkBuffer src, VkDeviceSize srcOffset,
                       const Image& image, VkImageLayout oldLayout, VkImageLayout finalLayout);

// Records a copy of all of image's texels (tightly packed) into dst at dstOffset, made
// visible to the host; the image is in `layout`, last used as `lastUse`, and stays in
// `layout`. Read dst once the frame's fence has signalled (per-frame headless output).
void recordImageReadback(VkCommandBuffer cmd, const Image& image, VkImageLayout layout,
                         StageAccess lastUse, VkBuffer dst, VkDeviceSize dstOffset);

// Blocking uploads through a temporary staging buffer (load time, tests).
Status uploadBufferNow(Device& device, const Buffer& dst, VkDeviceSize dstOffset,
                       std::span<const std::byte> data, StageAccess dstUse);
Status uploadImageNow(Device& device, const Image& image, std::span<const std::byte> texels,
                      VkImageLayout oldLayout, VkImageLayout finalLayout);

// Blocking readback: the image's texels, tightly packed rows (RGBA8: 4 bytes per pixel),
// all layers one after the other. The image is in `layout` and stays in it.
Result<std::vector<uint8_t>> readbackImage(Device& device, const Image& image,
                                           VkImageLayout layout);
Result<std::vector<uint8_t>> readbackBuffer(Device& device, const Buffer& buffer,
                                            VkDeviceSize offset, VkDeviceSize size);

// The byte size of all of an image's texels when tightly packed (0: unknown format).
VkDeviceSize imageByteSize(const ImageDesc& desc);

}  // namespace tessera::vk
