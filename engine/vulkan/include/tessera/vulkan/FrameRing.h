#pragma once
// N frames in flight: per slot a command pool, a command buffer and a fence. begin() waits
// for the slot's previous submission and then runs the device's deletion queue for it,
// which is what makes deferred destruction safe.

#include <vulkan/vulkan.h>

#include <span>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

struct Frame {
    uint32_t slot = 0;
    uint64_t index = 0;  // frames begun before this one
    VkCommandBuffer cmd = VK_NULL_HANDLE;
};

class FrameRing {
public:
    static Result<FrameRing> create(Device& device);

    // Waits for the slot's fence, destroys what was retired in it, resets its commands and
    // begins recording.
    Result<Frame> begin();
    // Ends recording and submits; the slot's fence signals when the GPU is done.
    Status submit(std::span<const VkSemaphore> wait = {},
                  std::span<const VkPipelineStageFlags> waitStages = {},
                  std::span<const VkSemaphore> signal = {});
    // Waits for every submitted frame.
    Status waitAll();

    uint32_t framesInFlight() const { return static_cast<uint32_t>(m_slots.size()); }

private:
    struct Slot {
        Owned<VkCommandPool> pool;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        Owned<VkFence> fence;
    };

    Device* m_device = nullptr;
    std::vector<Slot> m_slots;
    uint64_t m_index = 0;
    bool m_recording = false;
};

}  // namespace tessera::vk
