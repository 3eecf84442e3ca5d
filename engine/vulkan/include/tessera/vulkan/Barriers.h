#pragma once
// Pipeline barriers as free functions. transitionImage() derives stages and access masks
// from the two layouts for the transitions Tessera uses; imageBarrier() takes them explicitly.

#include <vulkan/vulkan.h>

namespace tessera::vk {

struct StageAccess {
    VkPipelineStageFlags stage;
    VkAccessFlags access;
};

// The stages and accesses that use an image in `layout` (for the layouts Tessera uses).
StageAccess layoutUsage(VkImageLayout layout);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout, StageAccess src,
                  StageAccess dst, uint32_t layers = 1);

// Transitions every layer and the single mip level of `image` from oldLayout to newLayout,
// waiting for the work that layoutUsage(oldLayout) describes.
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                     VkImageLayout oldLayout, VkImageLayout newLayout, uint32_t layers = 1);

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, StageAccess src, StageAccess dst,
                   VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE);

void memoryBarrier(VkCommandBuffer cmd, StageAccess src, StageAccess dst);

}  // namespace tessera::vk
