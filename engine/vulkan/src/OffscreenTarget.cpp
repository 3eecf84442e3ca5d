#include "tessera/vulkan/OffscreenTarget.h"

#include <fmt/format.h>

#include <vector>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/RenderPass.h"

namespace tessera::vk {

Result<OffscreenTarget> OffscreenTarget::create(Device& device, const OffscreenTargetDesc& desc,
                                                std::string_view name) {
    OffscreenTarget target;
    target.m_desc = desc;
    ImageDesc colour;
    colour.extent = desc.extent;
    colour.format = desc.colourFormat;
    colour.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                   desc.extraColourUsage;
    TESSERA_TRY(target.m_colour, createImage(device, colour, fmt::format("{} colour", name)));
    std::vector<VkImageView> views{target.m_colour.view.get()};
    if (desc.depth) {
        TESSERA_TRY(target.m_depthFormat, chooseDepthFormat(device));
        ImageDesc depth;
        depth.extent = desc.extent;
        depth.format = target.m_depthFormat;
        depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
        depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
        TESSERA_TRY(target.m_depth, createImage(device, depth, fmt::format("{} depth", name)));
        views.push_back(target.m_depth.view.get());
    }
    RenderPassDesc pass;
    pass.colourFormat = desc.colourFormat;
    pass.depthFormat = target.m_depthFormat;
    pass.colourFinalLayout = desc.finalLayout;
    TESSERA_TRY(target.m_renderPass,
                createRenderPass(device, pass, fmt::format("{} render pass", name)));
    TESSERA_TRY(target.m_framebuffer,
                createFramebuffer(device, target.m_renderPass.get(), views, desc.extent,
                                  fmt::format("{} framebuffer", name)));
    return target;
}

void OffscreenTarget::begin(VkCommandBuffer cmd, const std::array<float, 4>& clearColour,
                            float clearDepth) const {
    VkClearValue clears[2]{};
    for (int i = 0; i < 4; ++i) clears[0].color.float32[i] = clearColour[i];
    clears[1].depthStencil = {clearDepth, 0};
    VkRenderPassBeginInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    info.renderPass = m_renderPass.get();
    info.framebuffer = m_framebuffer.get();
    info.renderArea = {{0, 0}, m_desc.extent};
    info.clearValueCount = m_desc.depth ? 2 : 1;
    info.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
    setViewportAndScissor(cmd, m_desc.extent);
}

void OffscreenTarget::end(VkCommandBuffer cmd) const {
    vkCmdEndRenderPass(cmd);
}

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
    const VkViewport viewport{
        0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height),
        0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace tessera::vk
