#pragma once
// Listing and choosing physical devices: a discrete GPU first, then an integrated one, then
// a virtual one, then a CPU device (Mesa's lavapipe); `--device N` picks by index.

#include <vulkan/vulkan.h>

#include <optional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::vk {

struct PhysicalDeviceInfo {
    uint32_t index = 0;  // position in vkEnumeratePhysicalDevices' order (what --device takes)
    VkPhysicalDevice handle = VK_NULL_HANDLE;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
    // A queue family with graphics and compute (and presentation when a surface was
    // given), if the device has one.
    std::optional<uint32_t> queueFamily;
    // Why the device cannot be used, empty when it can.
    std::string unsuitable;
};

const char* deviceTypeName(VkPhysicalDeviceType type);

// Every physical device, suitable or not. surface may be VK_NULL_HANDLE (headless).
Result<std::vector<PhysicalDeviceInfo>> listPhysicalDevices(VkInstance instance,
                                                            VkSurfaceKHR surface);

// The device at `index` (an error when out of range or unsuitable), or the best suitable
// one by type when no index is given. An error when there is none.
Result<PhysicalDeviceInfo> selectPhysicalDevice(const std::vector<PhysicalDeviceInfo>& devices,
                                                std::optional<uint32_t> index);

// One line per device, e.g. "0: llvmpipe (cpu, Vulkan 1.3)", for `--list-devices`.
std::string describeDevices(const std::vector<PhysicalDeviceInfo>& devices);

}  // namespace tessera::vk
