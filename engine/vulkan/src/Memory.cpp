#include "tessera/vulkan/Memory.h"

#include <fmt/format.h>

#include <algorithm>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props,
                                       uint32_t typeBits, VkMemoryPropertyFlags required,
                                       VkMemoryPropertyFlags preferred) {
    std::optional<uint32_t> fallback;
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i))) continue;
        const VkMemoryPropertyFlags flags = props.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (!fallback) fallback = i;
    }
    return fallback;
}

Result<Allocation> allocateMemory(Device& device, const VkMemoryRequirements& requirements,
                                  MemoryUsage usage, std::string_view name) {
    VkMemoryPropertyFlags required = 0;
    VkMemoryPropertyFlags preferred = 0;
    switch (usage) {
        case MemoryUsage::GpuOnly:
            preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
            break;
        case MemoryUsage::Upload:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
            break;
        case MemoryUsage::Readback:
            required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    const auto type =
        findMemoryType(device.memoryProperties(), requirements.memoryTypeBits, required, preferred);
    if (!type) return makeError("{}: no suitable Vulkan memory type", name);

    VkMemoryAllocateInfo info{};

    info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = *type;
    TESSERA_CHECK(device.reserveMemory(requirements.size, name));
    VkDeviceMemory memory = VK_NULL_HANDLE;
    const VkResult result = vkAllocateMemory(device.handle(), &info, nullptr, &memory);
    if (result != VK_SUCCESS) {
        device.unreserveMemory(requirements.size);
        return makeError("{}: allocating {} bytes of GPU memory failed: {}", name,
                         requirements.size, resultName(result));
    }

    Allocation allocation;
    allocation.memory = Owned<VkDeviceMemory>(device, memory, name, requirements.size);
    allocation.size = requirements.size;
    const VkMemoryPropertyFlags flags = device.memoryProperties().memoryTypes[*type].propertyFlags;
    allocation.coherent = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    if (usage != MemoryUsage::GpuOnly)
        TESSERA_VK_CHECK(vkMapMemory, device.handle(), memory, 0, VK_WHOLE_SIZE, 0,
                         &allocation.mapped);
    return allocation;
}

Status flushMapped(Device& device, const Allocation& allocation) {
    if (allocation.coherent) return {};
    VkMappedMemoryRange range{};
    range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
    range.memory = allocation.memory.get();
    range.size = VK_WHOLE_SIZE;
    TESSERA_VK_CHECK(vkFlushMappedMemoryRanges, device.handle(), 1, &range);
    return {};
}

Status invalidateMapped(Device& device, const Allocation& allocation) {
    if (allocation.coherent) return {};
    VkMappedMemoryRange range{};
    range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
    range.memory = allocation.memory.get();
    range.size = VK_WHOLE_SIZE;
    TESSERA_VK_CHECK(vkInvalidateMappedMemoryRanges, device.handle(), 1, &range);
    return {};
}

Result<Buffer> createBuffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                            MemoryUsage memory, std::string_view name) {
    if (size == 0) return makeError("{}: a buffer of 0 bytes", name);
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer handle = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateBuffer, device.handle(), &info, nullptr, &handle);
    Buffer buffer;
    buffer.buffer = Owned<VkBuffer>(device, handle, name);
    buffer.size = size;
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device.handle(), handle, &requirements);
    TESSERA_TRY(buffer.allocation, allocateMemory(device, requirements, memory, name));
    TESSERA_VK_CHECK(vkBindBufferMemory, device.handle(), handle, buffer.allocation.memory.get(),
                     0);
    return buffer;
}

Result<Image> createImage(Device& device, const ImageDesc& desc, std::string_view name) {
    if (desc.extent.width == 0 || desc.extent.height == 0 || desc.layers == 0)
        return makeError("{}: an empty image ({}x{}x{})", name, desc.extent.width,
                         desc.extent.height, desc.layers);
    const VkPhysicalDeviceLimits& limits = device.properties().limits;
    if (desc.extent.width > limits.maxImageDimension2D ||
        desc.extent.height > limits.maxImageDimension2D)
        return makeError("{}: {}x{} exceeds the device's largest image ({})", name,
                         desc.extent.width, desc.extent.height, limits.maxImageDimension2D);
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.extent.width, desc.extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = desc.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage handle = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateImage, device.handle(), &info, nullptr, &handle);
    Image image;
    image.desc = desc;
    image.image = Owned<VkImage>(device, handle, name);
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device.handle(), handle, &requirements);
    TESSERA_TRY(image.allocation, allocateMemory(device, requirements, MemoryUsage::GpuOnly, name));
    TESSERA_VK_CHECK(vkBindImageMemory, device.handle(), handle, image.allocation.memory.get(), 0);

    // A view only where the usage allows one (transfer-only images have none).
    const VkImageUsageFlags viewUsages =
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
        VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
    if (!(desc.usage & viewUsages)) return image;
    VkImageViewCreateInfo viewInfo{};

    viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    viewInfo.image = handle;
    viewInfo.viewType = desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = desc.format;
    viewInfo.subresourceRange = {desc.aspect, 0, 1, 0, desc.layers};
    VkImageView view = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateImageView, device.handle(), &viewInfo, nullptr, &view);
    image.view = Owned<VkImageView>(device, view, fmt::format("{} view", name));
    return image;
}

Result<Owned<VkSampler>> createSampler(Device& device, VkFilter filter,
                                       VkSamplerAddressMode addressMode, float maxAnisotropy,
                                       std::string_view name) {
    VkSamplerCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    info.magFilter = filter;
    info.minFilter = filter;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = addressMode;
    info.addressModeV = addressMode;
    info.addressModeW = addressMode;
    const float limit = device.properties().limits.maxSamplerAnisotropy;
    if (device.anisotropyEnabled() && maxAnisotropy > 1.0f) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(maxAnisotropy, limit);
    }
    info.maxLod = 0.0f;
    VkSampler sampler = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateSampler, device.handle(), &info, nullptr, &sampler);
    return Owned<VkSampler>(device, sampler, name);
}

uint32_t formatTexelSize(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8_UNORM:
            return 1;
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_B8G8R8A8_UNORM:
        case VK_FORMAT_B8G8R8A8_SRGB:
        case VK_FORMAT_R32_UINT:
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_D32_SFLOAT:
            return 4;
        case VK_FORMAT_R16_UINT:
            return 2;
        case VK_FORMAT_R16G16B16A16_SFLOAT:
        case VK_FORMAT_R32G32_UINT:
            return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return 16;
        default:
            return 0;
    }
}

}  // namespace tessera::vk
