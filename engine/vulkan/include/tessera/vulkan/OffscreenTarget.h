#pragma once
// A headless render target: an RGBA8 colour image (+ optional depth) with its render pass
// and framebuffer. The colour image ends the pass in desc.finalLayout (transfer source by
// default, ready for readbackImage()).

#include <vulkan/vulkan.h>

#include <array>
#include <string_view>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

struct OffscreenTargetDesc {
    VkExtent2D extent{};
    VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM;
    bool depth = true;
    VkImageLayout finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    // Added to COLOR_ATTACHMENT | TRANSFER_SRC (e.g. SAMPLED for blending passes).
    VkImageUsageFlags extraColourUsage = VK_IMAGE_USAGE_SAMPLED_BIT;
};

class OffscreenTarget {
public:
    static Result<OffscreenTarget> create(Device& device, const OffscreenTargetDesc& desc,
                                          std::string_view name);

    // Begins the render pass (clearing colour and depth) and sets a full-target viewport
    // and scissor.
    void begin(VkCommandBuffer cmd, const std::array<float, 4>& clearColour,
               float clearDepth = 1.0f) const;
    void end(VkCommandBuffer cmd) const;

    VkRenderPass renderPass() const { return m_renderPass.get(); }
    VkFramebuffer framebuffer() const { return m_framebuffer.get(); }
    const Image& colour() const { return m_colour; }
    const Image& depth() const { return m_depth; }
    VkFormat depthFormat() const { return m_depthFormat; }
    VkExtent2D extent() const { return m_desc.extent; }
    const OffscreenTargetDesc& desc() const { return m_desc; }

private:
    OffscreenTargetDesc m_desc;
    VkFormat m_depthFormat = VK_FORMAT_UNDEFINED;
    Image m_colour;
    Image m_depth;
    Owned<VkRenderPass> m_renderPass;
    Owned<VkFramebuffer> m_framebuffer;
};

// Sets a viewport and scissor covering `extent` (origin top-left, depth 0..1).
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace tessera::vk
