#pragma once
// The swapchain of a window surface: creation and re-creation on resize (the old one is
// handed to the new one and retired through the deletion queue), acquire and present that
// report "out of date" instead of failing, and a render pass for its images (final layout
// PRESENT_SRC, as ImGui's Vulkan backend expects a VkRenderPass). The swapchain is retired
// through the deletion queue like everything else: call Device::waitIdle() before the
// Surface is destroyed. Acquire semaphores are the caller's (one per frame slot).

#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

struct SwapchainOptions {
    bool vsync = true;  // FIFO; otherwise MAILBOX or IMMEDIATE when offered
};

class Swapchain {
public:
    // extent: the window's framebuffer size (must not be 0x0: do not create while minimised).
    static Result<Swapchain> create(Device& device, VkSurfaceKHR surface, VkExtent2D extent,
                                    const SwapchainOptions& options);

    // Re-creates for a new size; the caller has waited for the frames using the old images
    // (FrameRing::waitAll).
    Status recreate(VkExtent2D extent);

    // The index of the next image, signalling `acquired`; empty when the swapchain is out
    // of date (re-create and skip the frame).
    Result<std::optional<uint32_t>> acquire(VkSemaphore acquired);
    // Presents `image` after renderFinished(image) signals; false when out of date or
    // suboptimal (re-create before the next frame).
    Result<bool> present(uint32_t image);

    VkSwapchainKHR handle() const { return m_swapchain.get(); }
    VkFormat format() const { return m_format; }
    VkExtent2D extent() const { return m_extent; }
    uint32_t imageCount() const { return static_cast<uint32_t>(m_images.size()); }
    VkImage image(uint32_t i) const { return m_images[i]; }
    VkImageView view(uint32_t i) const { return m_views[i].get(); }
    VkFramebuffer framebuffer(uint32_t i) const { return m_framebuffers[i].get(); }
    VkRenderPass renderPass() const { return m_renderPass.get(); }
    // Signalled by the frame that renders image i, waited on by its presentation (one per
    // image, so a semaphore is never reused while a presentation may still wait on it).
    VkSemaphore renderFinished(uint32_t i) const { return m_renderFinished[i].get(); }

private:
    Status build(VkExtent2D extent);

    Device* m_device = nullptr;
    VkSurfaceKHR m_surface = VK_NULL_HANDLE;
    SwapchainOptions m_options;
    VkFormat m_format = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR m_colourSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    VkExtent2D m_extent{};
    Owned<VkSwapchainKHR> m_swapchain;
    Owned<VkRenderPass> m_renderPass;
    std::vector<VkImage> m_images;
    std::vector<Owned<VkImageView>> m_views;
    std::vector<Owned<VkFramebuffer>> m_framebuffers;
    std::vector<Owned<VkSemaphore>> m_renderFinished;
};

}  // namespace tessera::vk
