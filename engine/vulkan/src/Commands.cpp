#include "tessera/vulkan/Commands.h"

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

Result<Owned<VkCommandPool>> createCommandPool(Device& device, VkCommandPoolCreateFlags flags,
                                               std::string_view name) {
    VkCommandPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    info.flags = flags;
    info.queueFamilyIndex = device.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateCommandPool, device.handle(), &info, nullptr, &pool);
    return Owned<VkCommandPool>(device, pool, name);
}

Result<VkCommandBuffer> allocateCommandBuffer(Device& device, VkCommandPool pool) {
    VkCommandBufferAllocateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    info.commandPool = pool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkAllocateCommandBuffers, device.handle(), &info, &cmd);
    return cmd;
}

Result<Owned<VkFence>> createFence(Device& device, bool signalled, std::string_view name) {
    VkFenceCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    if (signalled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkFence fence = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateFence, device.handle(), &info, nullptr, &fence);
    return Owned<VkFence>(device, fence, name);
}

Result<Owned<VkSemaphore>> createSemaphore(Device& device, std::string_view name) {
    VkSemaphoreCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateSemaphore, device.handle(), &info, nullptr, &semaphore);
    return Owned<VkSemaphore>(device, semaphore, name);
}

Status submitOnce(Device& device, const std::function<Status(VkCommandBuffer)>& record) {
    // The pool and fence are retired after the wait below, so deferred deletion is safe.
    TESSERA_TRY(auto pool, createCommandPool(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                             "one-time commands"));
    TESSERA_TRY(VkCommandBuffer cmd, allocateCommandBuffer(device, pool.get()));
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    TESSERA_VK_CHECK(vkBeginCommandBuffer, cmd, &begin);
    TESSERA_CHECK(record(cmd));
    TESSERA_VK_CHECK(vkEndCommandBuffer, cmd);
    TESSERA_TRY(auto fence, createFence(device, false, "one-time fence"));
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    const VkFence done = fence.get();
    TESSERA_VK_CHECK(vkQueueSubmit, device.queue(), 1, &submit, done);
    TESSERA_VK_CHECK(vkWaitForFences, device.handle(), 1, &done, VK_TRUE, UINT64_MAX);
    return {};
}

}  // namespace tessera::vk
