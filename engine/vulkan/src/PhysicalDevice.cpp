#include "tessera/vulkan/PhysicalDevice.h"

#include <fmt/format.h>

#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {
namespace {

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 1;
        default:
            return 0;
    }
}

Result<std::optional<uint32_t>> findQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    for (uint32_t i = 0; i < count; ++i) {
        if ((families[i].queueFlags & wanted) != wanted) continue;
        if (surface != VK_NULL_HANDLE) {
            VkBool32 present = VK_FALSE;
            TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR, device, i, surface, &present);
            if (!present) continue;
        }
        return std::optional<uint32_t>(i);
    }
    return std::optional<uint32_t>();
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "cpu";
        default:
            return "other";
    }
}

Result<std::vector<PhysicalDeviceInfo>> listPhysicalDevices(VkInstance instance,
                                                            VkSurfaceKHR surface) {
    uint32_t count = 0;
    TESSERA_VK_CHECK(vkEnumeratePhysicalDevices, instance, &count, nullptr);
    std::vector<VkPhysicalDevice> handles(count);
    TESSERA_VK_CHECK(vkEnumeratePhysicalDevices, instance, &count, handles.data());
    std::vector<PhysicalDeviceInfo> devices;
    for (uint32_t i = 0; i < count; ++i) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(handles[i], &props);
        PhysicalDeviceInfo info;
        info.index = i;
        info.handle = handles[i];
        info.name = props.deviceName;
        info.type = props.deviceType;
        info.apiVersion = props.apiVersion;
        TESSERA_TRY(info.queueFamily, findQueueFamily(handles[i], surface));
        if (props.apiVersion < VK_API_VERSION_1_2)
            info.unsuitable = fmt::format("supports Vulkan {}.{} only, 1.2 is needed",
                                          VK_API_VERSION_MAJOR(props.apiVersion),
                                          VK_API_VERSION_MINOR(props.apiVersion));
        else if (!info.queueFamily)
            info.unsuitable = surface != VK_NULL_HANDLE
                                  ? "no queue with graphics, compute and presentation"
                                  : "no queue with graphics and compute";
        devices.push_back(std::move(info));
    }
    return devices;
}

Result<PhysicalDeviceInfo> selectPhysicalDevice(const std::vector<PhysicalDeviceInfo>& devices,
                                                std::optional<uint32_t> index) {
    if (devices.empty())
        return makeError(
            "no Vulkan device found (install the packages scripts/setup installs, e.g. "
            "mesa-vulkan-drivers for the CPU device lavapipe)");
    if (index) {
        if (*index >= devices.size())
            return makeError("Vulkan device {} does not exist (there are {}):\n{}", *index,
                             devices.size(), describeDevices(devices));
        const PhysicalDeviceInfo& chosen = devices[*index];
        if (!chosen.unsuitable.empty())
            return makeError("Vulkan device {} ({}) cannot be used: {}", *index, chosen.name,
                             chosen.unsuitable);
        return chosen;
    }
    const PhysicalDeviceInfo* best = nullptr;
    for (const auto& device : devices) {
        if (!device.unsuitable.empty()) continue;
        if (!best || typeRank(device.type) > typeRank(best->type)) best = &device;
    }
    if (!best) return makeError("no Vulkan device is suitable:\n{}", describeDevices(devices));
    return *best;
}

std::string describeDevices(const std::vector<PhysicalDeviceInfo>& devices) {
    std::string text;
    for (const auto& device : devices) {
        text += fmt::format("{}: {} ({}, Vulkan {}.{}){}{}\n", device.index, device.name,
                            deviceTypeName(device.type), VK_API_VERSION_MAJOR(device.apiVersion),
                            VK_API_VERSION_MINOR(device.apiVersion),
                            device.unsuitable.empty() ? "" : " unsuitable: ", device.unsuitable);
    }
    return text;
}

}  // namespace tessera::vk
