#pragma once
// Per-frame uploads through one host-visible buffer split into a segment per frame in
// flight: a segment is reused only after its frame's fence has signalled (beginFrame).
// An upload larger than a segment's free space gets its own staging buffer, retired at
// once: the deletion queue keeps it alive until the frame that reads it has finished.

#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Memory.h"

namespace tessera::vk {

class Device;

class StagingRing {
public:
    static Result<StagingRing> create(Device& device, VkDeviceSize bytesPerFrame);

    // Call after the fence of `slot` has signalled, before recording uploads for it.
    void beginFrame(uint32_t slot);

    Status uploadBuffer(VkCommandBuffer cmd, const Buffer& dst, VkDeviceSize dstOffset,
                        std::span<const std::byte> data, StageAccess dstUse);
    Status uploadImage(VkCommandBuffer cmd, const Image& image, std::span<const std::byte> texels,
                       VkImageLayout oldLayout, VkImageLayout finalLayout);

    VkDeviceSize bytesPerFrame() const { return m_segmentSize; }
    // Bytes staged this frame (ring and dedicated), for the streaming statistics.
    VkDeviceSize bytesStagedThisFrame() const { return m_stagedThisFrame; }
    uint32_t dedicatedThisFrame() const { return m_dedicatedThisFrame; }

private:
    struct Span {
        VkBuffer buffer;
        VkDeviceSize offset;
        std::byte* data;
    };
    Result<Span> stage(std::span<const std::byte> data);

    Device* m_device = nullptr;
    Buffer m_buffer;
    VkDeviceSize m_segmentSize = 0;
    VkDeviceSize m_alignment = 16;
    uint32_t m_slot = 0;
    VkDeviceSize m_used = 0;  // in the current slot's segment
    VkDeviceSize m_stagedThisFrame = 0;
    uint32_t m_dedicatedThisFrame = 0;
};

}  // namespace tessera::vk
