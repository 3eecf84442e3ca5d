#pragma once
// Pictures in the editor's window. Debian's ImGui 1.86 Vulkan backend draws no user
// textures, so images are put on the window with transfer blits before the UI is drawn:
// each frame a canvas of the window's size is cleared, the renderer's output and CPU images
// (uploaded once per change) are blitted into the screen rectangles the panels reserved
// (clipped to their windows), and the canvas goes to the swapchain through the viewer's
// FramePresenter. ImGui windows then draw over it, so one on top of an image hides it; the
// windows that show pictures draw no background of their own (it would dim their pictures).

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Memory.h"

namespace tessera::vk {
class Device;
}

namespace tessera::edit {

// An RGBA8 image uploaded for blitting (kept in TRANSFER_SRC_OPTIMAL).
struct GpuPicture {
    vk::Image image;
    int width = 0, height = 0;
    bool valid() const { return image.get() != VK_NULL_HANDLE; }
};

// Blocks (submitOnce): for uploads when a picture changes. Waits for the device to be idle
// first when `replace` holds a picture in use, then replaces it.
Status uploadPicture(vk::Device& device, std::span<const uint8_t> rgba, int width, int height,
                     GpuPicture& replace);

struct ScreenRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct Blit {
    VkImage source = VK_NULL_HANDLE;
    int width = 0, height = 0;      // source size
    bool sourceIsShaderRead = false;  // the renderer's output (SHADER_READ_ONLY), else TRANSFER_SRC
    ScreenRect target, clip;
    VkFilter filter = VK_FILTER_NEAREST;
};

class Canvas {
public:
    // Records: the canvas (re-created at `extent` when it changed: the caller waited for the
    // device) cleared, then the blits; leaves it in SHADER_READ_ONLY_OPTIMAL.
    Status record(vk::Device& device, VkCommandBuffer cmd, VkExtent2D extent, std::span<const Blit> blits);
    VkImage image() const { return m_image.get(); }
    VkExtent2D extent() const { return m_image.desc.extent; }

private:
    vk::Image m_image;
};

}  // namespace tessera::edit
