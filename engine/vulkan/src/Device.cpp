#include "tessera/vulkan/Device.h"

#include <cassert>
#include <string>

#include "tessera/core/Log.h"
#include "tessera/vulkan/Owned.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

void retireHandle(Device& device, VkObjectType type, uint64_t handle, uint64_t bytes) {
    device.deletionQueue().retire({type, handle, bytes});
}

void nameHandle(const Device& device, VkObjectType type, uint64_t handle, std::string_view name) {
    device.setName(type, handle, name);
}

Result<std::unique_ptr<Device>> Device::create(const Instance& instance,
                                               const DeviceOptions& options) {
    TESSERA_TRY(auto devices, listPhysicalDevices(instance.handle(), options.surface));
    TESSERA_TRY(PhysicalDeviceInfo chosen, selectPhysicalDevice(devices, options.deviceIndex));

    std::unique_ptr<Device> device(new Device());
    device->m_instance = instance.handle();
    device->m_info = chosen;
    vkGetPhysicalDeviceProperties(chosen.handle, &device->m_properties);
    vkGetPhysicalDeviceMemoryProperties(chosen.handle, &device->m_memory);
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(chosen.handle, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(chosen.handle, &familyCount, families.data());
    device->m_timestampValidBits = families[*chosen.queueFamily].timestampValidBits;

    std::vector<const char*> extensions;
    if (options.surface != VK_NULL_HANDLE) {
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
        device->m_swapchain = true;
    }

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{};
    queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queueInfo.queueFamilyIndex = *chosen.queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    // Only what the renderer uses: anisotropic filtering and pipeline statistics (the
    // fragment counts of --bench) when the device has them.
    VkPhysicalDeviceFeatures supported;
    vkGetPhysicalDeviceFeatures(chosen.handle, &supported);
    VkPhysicalDeviceFeatures features{};
    features.samplerAnisotropy = supported.samplerAnisotropy;
    device->m_anisotropy = supported.samplerAnisotropy == VK_TRUE;
    features.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
    device->m_pipelineStatistics = supported.pipelineStatisticsQuery == VK_TRUE;

    VkDeviceCreateInfo info{};

    info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.pEnabledFeatures = &features;
    TESSERA_VK_CHECK(vkCreateDevice, chosen.handle, &info, nullptr, &device->m_device);
    vkGetDeviceQueue(device->m_device, *chosen.queueFamily, 0, &device->m_queue);

    if (instance.debugUtilsEnabled())
        device->m_setName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(instance.handle(), "vkSetDebugUtilsObjectNameEXT"));
    Device* raw = device.get();
    device->m_deletion = std::make_unique<DeletionQueue>(
        std::max(1u, options.framesInFlight),
        [raw](const RetiredHandle& handle) { raw->destroyRetired(handle); });
    device->setName(VK_OBJECT_TYPE_QUEUE, handleBits(device->m_queue), "main queue");
    logInfo("vulkan: using device {} ({})", chosen.name, deviceTypeName(chosen.type));
    return device;
}

Device::~Device() {
    if (m_device == VK_NULL_HANDLE) return;
    vkDeviceWaitIdle(m_device);
    m_deletion->flush();
    assert(m_bytesInUse == 0 && "device memory outlived its device");
    vkDestroyDevice(m_device, nullptr);
}

Status Device::waitIdle() {
    TESSERA_VK_CHECK(vkDeviceWaitIdle, m_device);
    m_deletion->flush();
    return {};
}

void Device::setName(VkObjectType type, uint64_t handle, std::string_view name) const {
    if (!m_setName || name.empty()) return;
    const std::string text(name);
    VkDebugUtilsObjectNameInfoEXT info{};
    info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT;
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = text.c_str();
    // A failed name only loses a debugging aid; nothing to report.
    (void)m_setName(m_device, &info);
}

MemoryStats Device::memoryStats() const {
    return {m_bytesInUse.load(), m_allocations.load(), m_peakBytes.load()};
}

Status Device::reserveMemory(uint64_t bytes, std::string_view name) {
    const uint64_t now = m_bytesInUse.fetch_add(bytes) + bytes;
    const uint64_t count = m_allocations.fetch_add(1) + 1;
    const uint64_t budget = m_budget.load();
    if (budget != 0 && now > budget) {
        unreserveMemory(bytes);
        return makeError("{}: {} bytes would exceed the GPU memory budget ({} of {} bytes in use)",
                         name, bytes, now - bytes, budget);
    }
    if (count > m_properties.limits.maxMemoryAllocationCount) {
        unreserveMemory(bytes);
        return makeError("{}: the device allows at most {} memory allocations", name,
                         m_properties.limits.maxMemoryAllocationCount);
    }
    uint64_t peak = m_peakBytes.load();
    while (now > peak && !m_peakBytes.compare_exchange_weak(peak, now)) {
    }
    return {};
}

void Device::unreserveMemory(uint64_t bytes) {
    m_bytesInUse -= bytes;
    m_allocations--;
}

void Device::destroyRetired(const RetiredHandle& retired) {
    VkDevice d = m_device;
    const uint64_t h = retired.handle;
    switch (retired.type) {
        case VK_OBJECT_TYPE_BUFFER:
            vkDestroyBuffer(d, reinterpret_cast<VkBuffer>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_IMAGE:
            vkDestroyImage(d, reinterpret_cast<VkImage>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_IMAGE_VIEW:
            vkDestroyImageView(d, reinterpret_cast<VkImageView>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_SAMPLER:
            vkDestroySampler(d, reinterpret_cast<VkSampler>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_DEVICE_MEMORY:
            vkFreeMemory(d, reinterpret_cast<VkDeviceMemory>(h), nullptr);
            m_bytesInUse -= retired.bytes;
            m_allocations--;
            break;
        case VK_OBJECT_TYPE_PIPELINE:
            vkDestroyPipeline(d, reinterpret_cast<VkPipeline>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_PIPELINE_LAYOUT:
            vkDestroyPipelineLayout(d, reinterpret_cast<VkPipelineLayout>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT:
            vkDestroyDescriptorSetLayout(d, reinterpret_cast<VkDescriptorSetLayout>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_DESCRIPTOR_POOL:
            vkDestroyDescriptorPool(d, reinterpret_cast<VkDescriptorPool>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_RENDER_PASS:
            vkDestroyRenderPass(d, reinterpret_cast<VkRenderPass>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_FRAMEBUFFER:
            vkDestroyFramebuffer(d, reinterpret_cast<VkFramebuffer>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_COMMAND_POOL:
            vkDestroyCommandPool(d, reinterpret_cast<VkCommandPool>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_FENCE:
            vkDestroyFence(d, reinterpret_cast<VkFence>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_SEMAPHORE:
            vkDestroySemaphore(d, reinterpret_cast<VkSemaphore>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_QUERY_POOL:
            vkDestroyQueryPool(d, reinterpret_cast<VkQueryPool>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_SHADER_MODULE:
            vkDestroyShaderModule(d, reinterpret_cast<VkShaderModule>(h), nullptr);
            break;
        case VK_OBJECT_TYPE_SWAPCHAIN_KHR:
            vkDestroySwapchainKHR(d, reinterpret_cast<VkSwapchainKHR>(h), nullptr);
            break;
        default:
            assert(false && "Owned<> of an unknown handle type");
            break;
    }
}

}  // namespace tessera::vk
