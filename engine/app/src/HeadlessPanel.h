#pragma once
// The debug panel over headless frames (--panel): each rendered frame is uploaded into an
// RGBA8 image, the panel is drawn over it in a render pass that keeps those pixels (LOAD),
// and the result is read back. Headless output carries no panel unless asked.

#include <cstdint>
#include <memory>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/ui/DebugPanel.h"
#include "tessera/ui/ImGuiLayer.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::app {

class HeadlessPanel {
public:
    static Result<std::unique_ptr<HeadlessPanel>> create(vk::Device& device, uint32_t width,
                                                          uint32_t height, double frameSeconds);

    // `pixels`: the frame (RGBA8, width * height * 4, rows top to bottom), replaced by the
    // frame with the panel drawn over it. `state` is what the panel shows as set.
    Status drawOver(std::vector<uint8_t>& pixels, const ui::PanelInput& input,
                    ui::PanelState& state);

private:
    HeadlessPanel() = default;
    vk::Device* m_device = nullptr;
    uint32_t m_width = 0, m_height = 0;
    bool m_laidOut = false;  // ImGui has had its layout frame
    vk::Image m_image;
    vk::Owned<VkRenderPass> m_pass;
    vk::Owned<VkFramebuffer> m_framebuffer;
    vk::Buffer m_upload;
    vk::Buffer m_readback;
    std::unique_ptr<ui::ImGuiLayer> m_ui;  // last: destroyed first, while the device lives
};

}  // namespace tessera::app
