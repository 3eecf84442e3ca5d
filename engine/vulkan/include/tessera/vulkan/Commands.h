#pragma once
// Command pools, synchronisation objects and one-time submission.

#include <vulkan/vulkan.h>

#include <functional>
#include <string_view>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

Result<Owned<VkCommandPool>> createCommandPool(Device& device, VkCommandPoolCreateFlags flags,
                                               std::string_view name);
Result<VkCommandBuffer> allocateCommandBuffer(Device& device, VkCommandPool pool);
Result<Owned<VkFence>> createFence(Device& device, bool signalled, std::string_view name);
Result<Owned<VkSemaphore>> createSemaphore(Device& device, std::string_view name);

// Records commands with `record`, submits them to the device's queue and waits for them to
// finish (uploads at load time, readbacks, tests). Not for per-frame work: it stalls.
// `record` may fail; its error is returned and nothing is submitted.
Status submitOnce(Device& device, const std::function<Status(VkCommandBuffer)>& record);

}  // namespace tessera::vk
