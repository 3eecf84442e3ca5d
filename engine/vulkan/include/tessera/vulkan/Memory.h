#pragma once
// Device memory: one allocation per resource with memory-type selection, counted in the
// device's MemoryStats (the runtime's GPU budget). Buffers and images own their memory.

#include <vulkan/vulkan.h>

#include <optional>
#include <string_view>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

enum class MemoryUsage {
    GpuOnly,   // device-local
    Upload,    // host-visible and coherent, mapped: staging and per-frame constants
    Readback,  // host-visible, cached when possible, mapped: GPU -> CPU copies
};

// The index of a memory type allowed by typeBits that has all `required` flags, preferring
// one that also has `preferred`; empty when none has the required flags.
std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props,
                                       uint32_t typeBits, VkMemoryPropertyFlags required,
                                       VkMemoryPropertyFlags preferred);

struct Allocation {
    Owned<VkDeviceMemory> memory;
    void* mapped = nullptr;  // host-visible usages only; unmapped implicitly when freed
    VkDeviceSize size = 0;
    bool coherent = true;
};

Result<Allocation> allocateMemory(Device& device, const VkMemoryRequirements& requirements,
                                  MemoryUsage usage, std::string_view name);

struct Buffer {
    Allocation allocation;  // declared first: freed after the buffer that uses it
    Owned<VkBuffer> buffer;
    VkDeviceSize size = 0;

    VkBuffer get() const { return buffer.get(); }
    void* mapped() const { return allocation.mapped; }
};

Result<Buffer> createBuffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                            MemoryUsage memory, std::string_view name);

// Makes host writes visible (non-coherent memory) / device writes visible to the host.
Status flushMapped(Device& device, const Allocation& allocation);
Status invalidateMapped(Device& device, const Allocation& allocation);

struct ImageDesc {
    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = 0;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t layers = 1;  // > 1: a 2D array image and view
};

// A 2D image in device-local memory with a view over all of it (none for transfer-only
// usage); starts in VK_IMAGE_LAYOUT_UNDEFINED.
struct Image {
    Allocation allocation;
    Owned<VkImage> image;
    Owned<VkImageView> view;
    ImageDesc desc;

    VkImage get() const { return image.get(); }
};

Result<Image> createImage(Device& device, const ImageDesc& desc, std::string_view name);

// A sampler with one filter for min/mag (no mips) and one address mode for u and v;
// anisotropy when the device has it enabled and maxAnisotropy > 1.
Result<Owned<VkSampler>> createSampler(Device& device, VkFilter filter,
                                       VkSamplerAddressMode addressMode, float maxAnisotropy,
                                       std::string_view name);

// The size in bytes of one texel of the formats Tessera uses (0 for others).
uint32_t formatTexelSize(VkFormat format);

}  // namespace tessera::vk
