#include "tessera/vulkan/FrameRing.h"

#include <fmt/format.h>

#include <cassert>

#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

Result<FrameRing> FrameRing::create(Device& device) {
    FrameRing ring;
    ring.m_device = &device;
    for (uint32_t i = 0; i < device.framesInFlight(); ++i) {
        Slot slot;
        TESSERA_TRY(slot.pool, createCommandPool(device, 0, fmt::format("frame {} commands", i)));
        TESSERA_TRY(slot.cmd, allocateCommandBuffer(device, slot.pool.get()));
        device.setName(VK_OBJECT_TYPE_COMMAND_BUFFER, handleBits(slot.cmd),
                       fmt::format("frame {} command buffer", i));
        TESSERA_TRY(slot.fence, createFence(device, true, fmt::format("frame {} fence", i)));
        ring.m_slots.push_back(std::move(slot));
    }
    return ring;
}

Result<Frame> FrameRing::begin() {
    assert(!m_recording);
    const uint32_t index = static_cast<uint32_t>(m_index % m_slots.size());
    Slot& slot = m_slots[index];
    const VkDevice device = m_device->handle();
    const VkFence fence = slot.fence.get();
    TESSERA_VK_CHECK(vkWaitForFences, device, 1, &fence, VK_TRUE, UINT64_MAX);
    TESSERA_VK_CHECK(vkResetFences, device, 1, &fence);
    m_device->deletionQueue().beginFrame(index);
    TESSERA_VK_CHECK(vkResetCommandPool, device, slot.pool.get(), 0);
    VkCommandBufferBeginInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    TESSERA_VK_CHECK(vkBeginCommandBuffer, slot.cmd, &info);
    m_recording = true;
    return Frame{index, m_index, slot.cmd};
}

Status FrameRing::submit(std::span<const VkSemaphore> wait,
                         std::span<const VkPipelineStageFlags> waitStages,
                         std::span<const VkSemaphore> signal) {
    assert(m_recording && wait.size() == waitStages.size());
    Slot& slot = m_slots[m_index % m_slots.size()];
    m_recording = false;
    m_index++;
    TESSERA_VK_CHECK(vkEndCommandBuffer, slot.cmd);
    VkSubmitInfo submitInfo{};
    submitInfo.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submitInfo.waitSemaphoreCount = static_cast<uint32_t>(wait.size());
    submitInfo.pWaitSemaphores = wait.data();
    submitInfo.pWaitDstStageMask = waitStages.data();
    submitInfo.commandBufferCount = 1;
    submitInfo.pCommandBuffers = &slot.cmd;
    submitInfo.signalSemaphoreCount = static_cast<uint32_t>(signal.size());
    submitInfo.pSignalSemaphores = signal.data();
    TESSERA_VK_CHECK(vkQueueSubmit, m_device->queue(), 1, &submitInfo, slot.fence.get());
    return {};
}

Status FrameRing::waitAll() {
    std::vector<VkFence> fences;
    for (const auto& slot : m_slots) fences.push_back(slot.fence.get());
    TESSERA_VK_CHECK(vkWaitForFences, m_device->handle(), static_cast<uint32_t>(fences.size()),
                     fences.data(), VK_TRUE, UINT64_MAX);
    return {};
}

}  // namespace tessera::vk
