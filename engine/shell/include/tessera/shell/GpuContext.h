#pragma once
// The Vulkan instance and device of a tessera-view or tessera-edit run, headless or for a
// window surface.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Instance.h"

namespace tessera::shell {

struct GpuContextOptions {
    std::optional<uint32_t> deviceIndex;
    bool validation = false;
    std::vector<std::string> instanceExtensions;  // the window's surface extensions
};

Result<vk::Instance> createInstance(const GpuContextOptions& options);
// When validation is on: one line with the counts, and each message (tests read them).
void reportValidation(const vk::Instance& instance);

// surface: VK_NULL_HANDLE for headless rendering.
Result<std::unique_ptr<vk::Device>> createDevice(const vk::Instance& instance,
                                                 const GpuContextOptions& options,
                                                 VkSurfaceKHR surface);

}  // namespace tessera::shell
