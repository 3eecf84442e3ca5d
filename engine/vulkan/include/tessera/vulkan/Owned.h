#pragma once
// Owned<H>: the move-only owner of one Vulkan handle created from a Device. Destroying (or
// resetting) an owner does not destroy the handle at once: it is retired into the device's
// deletion queue and destroyed once the GPU can no longer use it (the fence of the frame
// that retired it has signalled), so that a frame may drop a resource it just recorded.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string_view>
#include <utility>

namespace tessera::vk {

class Device;

// The VkObjectType of each handle type an Owned<> may hold (debug names and destruction).
template <class H>
struct HandleTraits;

#define TESSERA_VK_HANDLE_TRAITS(Handle, Type)      \
    template <>                                     \
    struct HandleTraits<Handle> {                   \
        static constexpr VkObjectType kType = Type; \
    }
TESSERA_VK_HANDLE_TRAITS(VkBuffer, VK_OBJECT_TYPE_BUFFER);
TESSERA_VK_HANDLE_TRAITS(VkImage, VK_OBJECT_TYPE_IMAGE);
TESSERA_VK_HANDLE_TRAITS(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW);
TESSERA_VK_HANDLE_TRAITS(VkSampler, VK_OBJECT_TYPE_SAMPLER);
TESSERA_VK_HANDLE_TRAITS(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY);
TESSERA_VK_HANDLE_TRAITS(VkPipeline, VK_OBJECT_TYPE_PIPELINE);
TESSERA_VK_HANDLE_TRAITS(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT);
TESSERA_VK_HANDLE_TRAITS(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT);
TESSERA_VK_HANDLE_TRAITS(VkDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL);
TESSERA_VK_HANDLE_TRAITS(VkRenderPass, VK_OBJECT_TYPE_RENDER_PASS);
TESSERA_VK_HANDLE_TRAITS(VkFramebuffer, VK_OBJECT_TYPE_FRAMEBUFFER);
TESSERA_VK_HANDLE_TRAITS(VkCommandPool, VK_OBJECT_TYPE_COMMAND_POOL);
TESSERA_VK_HANDLE_TRAITS(VkFence, VK_OBJECT_TYPE_FENCE);
TESSERA_VK_HANDLE_TRAITS(VkSemaphore, VK_OBJECT_TYPE_SEMAPHORE);
TESSERA_VK_HANDLE_TRAITS(VkQueryPool, VK_OBJECT_TYPE_QUERY_POOL);
TESSERA_VK_HANDLE_TRAITS(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE);
TESSERA_VK_HANDLE_TRAITS(VkSwapchainKHR, VK_OBJECT_TYPE_SWAPCHAIN_KHR);
#undef TESSERA_VK_HANDLE_TRAITS

// Non-dispatchable handles are pointers on 64-bit targets and uint64_t elsewhere; both
// round-trip through uint64_t, which is what debug names and the deletion queue store.
template <class H>
uint64_t handleBits(H handle) {
    return reinterpret_cast<uint64_t>(handle);
}

// Implemented in Device.cpp: queues the handle for destruction (bytes: the size of a
// VkDeviceMemory, taken off the device's memory statistics when it is freed).
void retireHandle(Device& device, VkObjectType type, uint64_t handle, uint64_t bytes);
// Implemented in Device.cpp: names the handle through VK_EXT_debug_utils when available.
void nameHandle(const Device& device, VkObjectType type, uint64_t handle, std::string_view name);

template <class H>
class Owned {
public:
    Owned() = default;
    // Takes ownership of handle (which may be VK_NULL_HANDLE) and gives it a debug name.
    Owned(Device& device, H handle, std::string_view name = {}, uint64_t bytes = 0)
        : m_device(&device), m_handle(handle), m_bytes(bytes) {
        if (m_handle != VK_NULL_HANDLE && !name.empty())
            nameHandle(device, HandleTraits<H>::kType, handleBits(m_handle), name);
    }
    ~Owned() { reset(); }

    Owned(const Owned&) = delete;
    Owned& operator=(const Owned&) = delete;
    Owned(Owned&& other) noexcept
        : m_device(other.m_device),
          m_handle(std::exchange(other.m_handle, VK_NULL_HANDLE)),
          m_bytes(std::exchange(other.m_bytes, 0)) {}
    Owned& operator=(Owned&& other) noexcept {
        if (this != &other) {
            reset();
            m_device = other.m_device;
            m_handle = std::exchange(other.m_handle, VK_NULL_HANDLE);
            m_bytes = std::exchange(other.m_bytes, 0);
        }
        return *this;
    }

    H get() const { return m_handle; }
    explicit operator bool() const { return m_handle != VK_NULL_HANDLE; }
    uint64_t bytes() const { return m_bytes; }

    // Retires the handle into the device's deletion queue (deferred destruction).
    void reset() {
        if (m_handle != VK_NULL_HANDLE)
            retireHandle(*m_device, HandleTraits<H>::kType, handleBits(m_handle), m_bytes);
        m_handle = VK_NULL_HANDLE;
        m_bytes = 0;
    }

private:
    Device* m_device = nullptr;
    H m_handle = VK_NULL_HANDLE;
    uint64_t m_bytes = 0;
};

}  // namespace tessera::vk
