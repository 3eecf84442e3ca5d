#include "tessera/vulkan/RenderPass.h"

#include <vector>

#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

Result<Owned<VkRenderPass>> createRenderPass(Device& device, const RenderPassDesc& desc,
                                             std::string_view name) {
    std::vector<VkAttachmentDescription> attachments;
    VkAttachmentDescription colour{};
    colour.format = desc.colourFormat;
    colour.samples = VK_SAMPLE_COUNT_1_BIT;
    colour.loadOp = desc.colourLoad;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    colour.initialLayout = desc.colourInitialLayout;
    colour.finalLayout = desc.colourFinalLayout;
    attachments.push_back(colour);
    const bool hasDepth = desc.depthFormat != VK_FORMAT_UNDEFINED;
    if (hasDepth) {
        VkAttachmentDescription depth{};
        depth.format = desc.depthFormat;
        depth.samples = VK_SAMPLE_COUNT_1_BIT;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        depth.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        depth.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        attachments.push_back(depth);
    }
    VkAttachmentReference colourRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colourRef;
    if (hasDepth) subpass.pDepthStencilAttachment = &depthRef;

    const VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                  VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                  VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags attachmentWrites =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    VkSubpassDependency dependencies[2]{};
    // Earlier uses of the attachments (last frame's pass, a readback copy, sampling,
    // presentation engine via the acquire semaphore's stage) finish before we write.
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = attachmentStages | VK_PIPELINE_STAGE_TRANSFER_BIT |
                                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
    dependencies[0].srcAccessMask = attachmentWrites;
    dependencies[0].dstStageMask = attachmentStages;
    dependencies[0].dstAccessMask = attachmentWrites | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    // Our writes become visible to whoever uses the final layout next.
    const StageAccess next = layoutUsage(desc.colourFinalLayout);
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = attachmentStages;
    dependencies[1].srcAccessMask = attachmentWrites;
    dependencies[1].dstStageMask = next.stage;
    dependencies[1].dstAccessMask = next.access;

    VkRenderPassCreateInfo info{};

    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = static_cast<uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateRenderPass, device.handle(), &info, nullptr, &pass);
    return Owned<VkRenderPass>(device, pass, name);
}

Result<Owned<VkFramebuffer>> createFramebuffer(Device& device, VkRenderPass pass,
                                               std::span<const VkImageView> attachments,
                                               VkExtent2D extent, std::string_view name) {
    VkFramebufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    info.renderPass = pass;
    info.attachmentCount = static_cast<uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateFramebuffer, device.handle(), &info, nullptr, &framebuffer);
    return Owned<VkFramebuffer>(device, framebuffer, name);
}

Result<VkFormat> chooseDepthFormat(const Device& device) {
    for (VkFormat format :
         {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(device.physical(), format, &props);
        if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)
            return format;
    }
    return makeError("the Vulkan device has no depth attachment format");
}

}  // namespace tessera::vk
