#pragma once
// Render passes and framebuffers. Tessera keeps classic render passes (not dynamic
// rendering) because Debian's Dear ImGui 1.86 Vulkan backend needs a VkRenderPass.

#include <vulkan/vulkan.h>

#include <span>
#include <string_view>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

struct RenderPassDesc {
    VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment
    // CLEAR starts from the clear values; LOAD keeps what is there (e.g. UI over a frame).
    VkAttachmentLoadOp colourLoad = VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkImageLayout colourInitialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    // TRANSFER_SRC for readback, SHADER_READ_ONLY for sampling, PRESENT_SRC for swapchains.
    VkImageLayout colourFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
};

// One subpass; external dependencies order it after earlier attachment and transfer work
// and make its writes available to the stage that layoutUsage(colourFinalLayout) names.
Result<Owned<VkRenderPass>> createRenderPass(Device& device, const RenderPassDesc& desc,
                                             std::string_view name);

Result<Owned<VkFramebuffer>> createFramebuffer(Device& device, VkRenderPass pass,
                                               std::span<const VkImageView> attachments,
                                               VkExtent2D extent, std::string_view name);

// The first depth format with optimal-tiling attachment support (D32, then D24S8, D16).
Result<VkFormat> chooseDepthFormat(const Device& device);

}  // namespace tessera::vk
