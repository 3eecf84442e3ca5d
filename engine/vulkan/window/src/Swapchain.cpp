#include "tessera/vulkan/window/Swapchain.h"

#include <fmt/format.h>

#include <algorithm>

#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/RenderPass.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {
namespace {

VkSurfaceFormatKHR chooseFormat(const std::vector<VkSurfaceFormatKHR>& formats) {
    // UNORM: the renderer writes display-referred values itself (as the offscreen target).
    for (const auto& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
            return f;
    return formats.front();
}

VkPresentModeKHR choosePresentMode(const std::vector<VkPresentModeKHR>& modes, bool vsync) {
    if (!vsync) {
        for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
            if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
    }
    return VK_PRESENT_MODE_FIFO_KHR;  // always supported
}

}  // namespace

Result<Swapchain> Swapchain::create(Device& device, VkSurfaceKHR surface, VkExtent2D extent,
                                    const SwapchainOptions& options) {
    if (!device.hasSwapchain())
        return makeError("the Vulkan device was created without a surface (headless)");
    Swapchain swapchain;
    swapchain.m_device = &device;
    swapchain.m_surface = surface;
    swapchain.m_options = options;
    uint32_t count = 0;
    TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR, device.physical(), surface, &count,
                     nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR, device.physical(), surface, &count,
                     formats.data());
    if (formats.empty()) return makeError("the window surface offers no formats");
    const VkSurfaceFormatKHR format = chooseFormat(formats);
    swapchain.m_format = format.format;
    swapchain.m_colourSpace = format.colorSpace;

    RenderPassDesc pass;
    pass.colourFormat = swapchain.m_format;
    pass.colourFinalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    TESSERA_TRY(swapchain.m_renderPass, createRenderPass(device, pass, "swapchain render pass"));
    TESSERA_CHECK(swapchain.build(extent));
    return swapchain;
}

Status Swapchain::recreate(VkExtent2D extent) {
    return build(extent);
}

Status Swapchain::build(VkExtent2D wanted) {
    Device& device = *m_device;
    VkSurfaceCapabilitiesKHR caps;
    TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR, device.physical(), m_surface,
                     &caps);
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {  // the surface lets the swapchain decide
        extent.width =
            std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height =
            std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent.width == 0 || extent.height == 0)
        return makeError("cannot create a swapchain for a minimised window");
    uint32_t modeCount = 0;
    TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR, device.physical(), m_surface,
                     &modeCount, nullptr);
    std::vector<VkPresentModeKHR> modes(modeCount);
    TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR, device.physical(), m_surface,
                     &modeCount, modes.data());

    uint32_t imageCount = std::max(caps.minImageCount + 1, device.framesInFlight());
    if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
    info.surface = m_surface;
    info.minImageCount = imageCount;
    info.imageFormat = m_format;
    info.imageColorSpace = m_colourSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                      (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    if (!(caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR))
        info.compositeAlpha = VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    info.presentMode = choosePresentMode(modes, m_options.vsync);
    info.clipped = VK_TRUE;
    info.oldSwapchain = m_swapchain.get();
    VkSwapchainKHR handle = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateSwapchainKHR, device.handle(), &info, nullptr, &handle);
    // The old swapchain, views and framebuffers are retired (deferred), not destroyed now.
    m_framebuffers.clear();
    m_views.clear();
    m_renderFinished.clear();
    m_swapchain = Owned<VkSwapchainKHR>(device, handle, "swapchain");
    m_extent = extent;

    uint32_t count = 0;
    TESSERA_VK_CHECK(vkGetSwapchainImagesKHR, device.handle(), handle, &count, nullptr);
    m_images.resize(count);
    TESSERA_VK_CHECK(vkGetSwapchainImagesKHR, device.handle(), handle, &count, m_images.data());
    for (uint32_t i = 0; i < count; ++i) {
        device.setName(VK_OBJECT_TYPE_IMAGE, handleBits(m_images[i]),
                       fmt::format("swapchain image {}", i));
        VkImageViewCreateInfo viewInfo{};
        viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
        viewInfo.image = m_images[i];
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = m_format;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        TESSERA_VK_CHECK(vkCreateImageView, device.handle(), &viewInfo, nullptr, &view);
        m_views.emplace_back(device, view, fmt::format("swapchain view {}", i));
        const VkImageView attachments[] = {view};
        TESSERA_TRY(auto framebuffer,
                    createFramebuffer(device, m_renderPass.get(), attachments, extent,
                                      fmt::format("swapchain framebuffer {}", i)));
        m_framebuffers.push_back(std::move(framebuffer));
        TESSERA_TRY(auto semaphore,
                    createSemaphore(device, fmt::format("swapchain render finished {}", i)));
        m_renderFinished.push_back(std::move(semaphore));
    }
    return {};
}

Result<std::optional<uint32_t>> Swapchain::acquire(VkSemaphore acquired) {
    uint32_t index = 0;
    const VkResult result = vkAcquireNextImageKHR(m_device->handle(), m_swapchain.get(), UINT64_MAX,
                                                  acquired, VK_NULL_HANDLE, &index);
    if (result == VK_ERROR_OUT_OF_DATE_KHR) return std::optional<uint32_t>();
    // SUBOPTIMAL still acquired an image (and signals the semaphore): use it, and let
    // present() report that the swapchain should be re-created.
    if (result != VK_SUCCESS && result != VK_SUBOPTIMAL_KHR)
        return makeError("vkAcquireNextImageKHR failed: {}", resultName(result));
    return std::optional<uint32_t>(index);
}

Result<bool> Swapchain::present(uint32_t image) {
    const VkSemaphore wait = m_renderFinished[image].get();
    const VkSwapchainKHR swapchain = m_swapchain.get();
    VkPresentInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain;
    info.pImageIndices = &image;
    const VkResult result = vkQueuePresentKHR(m_device->queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
    TESSERA_CHECK(check(result, "vkQueuePresentKHR"));
    return true;
}

}  // namespace tessera::vk
