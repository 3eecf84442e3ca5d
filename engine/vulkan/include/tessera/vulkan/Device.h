#pragma once
// The logical device with one graphics+compute queue, its deletion queue and its memory
// statistics. Created once and never moved (owners point at it): held in a unique_ptr.

#include <vulkan/vulkan.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/DeletionQueue.h"
#include "tessera/vulkan/Instance.h"
#include "tessera/vulkan/PhysicalDevice.h"

namespace tessera::vk {

inline constexpr uint32_t kDefaultFramesInFlight = 2;

struct DeviceOptions {
    std::optional<uint32_t> deviceIndex;    // --device N; the best device when empty
    VkSurfaceKHR surface = VK_NULL_HANDLE;  // when set: presentation and VK_KHR_swapchain
    uint32_t framesInFlight = kDefaultFramesInFlight;
};

// Bytes of device memory allocated through this device (what the GPU budget counts).
struct MemoryStats {
    uint64_t bytesInUse = 0;
    uint64_t allocations = 0;
    uint64_t peakBytes = 0;
};

class Device {
public:
    static Result<std::unique_ptr<Device>> create(const Instance& instance,
                                                  const DeviceOptions& options);
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    VkDevice handle() const { return m_device; }
    VkPhysicalDevice physical() const { return m_info.handle; }
    VkInstance instance() const { return m_instance; }
    const PhysicalDeviceInfo& info() const { return m_info; }
    const VkPhysicalDeviceProperties& properties() const { return m_properties; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return m_memory; }
    VkQueue queue() const { return m_queue; }
    uint32_t queueFamily() const { return *m_info.queueFamily; }
    // Bits of a timestamp query that are valid on the queue (0: no timestamps).
    uint32_t timestampValidBits() const { return m_timestampValidBits; }
    bool hasSwapchain() const { return m_swapchain; }
    bool anisotropyEnabled() const { return m_anisotropy; }
    // Pipeline statistics queries (FragmentCounter), enabled when the device has them.
    bool pipelineStatisticsEnabled() const { return m_pipelineStatistics; }

    DeletionQueue& deletionQueue() { return *m_deletion; }
    uint32_t framesInFlight() const { return m_deletion->framesInFlight(); }
    // Waits for the GPU to finish everything, then destroys every retired handle.
    Status waitIdle();

    // Names a handle through VK_EXT_debug_utils (a no-op without the extension).
    void setName(VkObjectType type, uint64_t handle, std::string_view name) const;

    MemoryStats memoryStats() const;
    // A cap on the bytes allocateMemory() may hold at once (0: none). An allocation over
    // it fails with an error that says so, and the caller (the streamer) evicts and retries.
    // Retired memory counts until the deletion queue frees it.
    void setMemoryBudget(uint64_t bytes) { m_budget = bytes; }
    uint64_t memoryBudget() const { return m_budget.load(); }
    // Called by the allocator before vkAllocateMemory: counts the bytes, or fails when
    // they exceed the budget or the device's allocation count limit.
    Status reserveMemory(uint64_t bytes, std::string_view name);
    // Undoes reserveMemory() when the allocation itself failed.
    void unreserveMemory(uint64_t bytes);

private:
    Device() = default;
    void destroyRetired(const RetiredHandle& handle);

    VkInstance m_instance = VK_NULL_HANDLE;
    VkDevice m_device = VK_NULL_HANDLE;
    PhysicalDeviceInfo m_info;
    VkPhysicalDeviceProperties m_properties{};
    VkPhysicalDeviceMemoryProperties m_memory{};
    VkQueue m_queue = VK_NULL_HANDLE;
    uint32_t m_timestampValidBits = 0;
    bool m_swapchain = false;
    bool m_anisotropy = false;
    bool m_pipelineStatistics = false;
    PFN_vkSetDebugUtilsObjectNameEXT m_setName = nullptr;
    std::unique_ptr<DeletionQueue> m_deletion;
    std::atomic<uint64_t> m_bytesInUse{0};
    std::atomic<uint64_t> m_allocations{0};
    std::atomic<uint64_t> m_peakBytes{0};
    std::atomic<uint64_t> m_budget{0};
};

}  // namespace tessera::vk
