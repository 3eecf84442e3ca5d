#include "tessera/vulkan/StagingRing.h"

#include <algorithm>
#include <cstring>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Transfer.h"

namespace tessera::vk {

Result<StagingRing> StagingRing::create(Device& device, VkDeviceSize bytesPerFrame) {
    StagingRing ring;
    ring.m_device = &device;
    // Copy offsets must suit every texel size we upload and the device's preference.
    ring.m_alignment =
        std::max<VkDeviceSize>(16, device.properties().limits.optimalBufferCopyOffsetAlignment);
    ring.m_segmentSize =
        (bytesPerFrame + ring.m_alignment - 1) / ring.m_alignment * ring.m_alignment;
    TESSERA_TRY(ring.m_buffer, createBuffer(device, ring.m_segmentSize * device.framesInFlight(),
                                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload,
                                            "staging ring"));
    return ring;
}

void StagingRing::beginFrame(uint32_t slot) {
    m_slot = slot;
    m_used = 0;
    m_stagedThisFrame = 0;
    m_dedicatedThisFrame = 0;
}

Result<StagingRing::Span> StagingRing::stage(std::span<const std::byte> data) {
    const VkDeviceSize size = data.size();
    m_stagedThisFrame += size;
    const VkDeviceSize start = (m_used + m_alignment - 1) / m_alignment * m_alignment;
    if (start <= m_segmentSize && size <= m_segmentSize - start) {
        const VkDeviceSize offset = m_slot * m_segmentSize + start;
        auto* bytes = static_cast<std::byte*>(m_buffer.mapped()) + offset;
        std::memcpy(bytes, data.data(), size);
        m_used = start + size;
        return Span{m_buffer.get(), offset, bytes};
    }
    // Too big for what is left: a buffer of its own, retired right away (deferred).
    TESSERA_TRY(Buffer dedicated, createBuffer(*m_device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                               MemoryUsage::Upload, "dedicated staging"));
    std::memcpy(dedicated.mapped(), data.data(), size);
    m_dedicatedThisFrame++;
    return Span{dedicated.get(), 0, static_cast<std::byte*>(dedicated.mapped())};
}

Status StagingRing::uploadBuffer(VkCommandBuffer cmd, const Buffer& dst, VkDeviceSize dstOffset,
                                 std::span<const std::byte> data, StageAccess dstUse) {
    if (data.empty()) return {};
    if (dstOffset > dst.size || data.size() > dst.size - dstOffset)
        return makeError("upload of {} bytes at {} overruns a buffer of {} bytes", data.size(),
                         dstOffset, dst.size);
    TESSERA_TRY(Span span, stage(data));
    recordBufferUpload(cmd, span.buffer, span.offset, dst.get(), dstOffset, data.size(), dstUse);
    return {};
}

Status StagingRing::uploadImage(VkCommandBuffer cmd, const Image& image,
                                std::span<const std::byte> texels, VkImageLayout oldLayout,
                                VkImageLayout finalLayout) {
    const VkDeviceSize size = imageByteSize(image.desc);
    if (size == 0 || texels.size() != size)
        return makeError("image upload of {} bytes, the {}x{} image needs {}", texels.size(),
                         image.desc.extent.width, image.desc.extent.height, size);
    TESSERA_TRY(Span span, stage(texels));
    recordImageUpload(cmd, span.buffer, span.offset, image, oldLayout, finalLayout);
    return {};
}

}  // namespace tessera::vk
