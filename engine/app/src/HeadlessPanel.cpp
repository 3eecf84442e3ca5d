#include "HeadlessPanel.h"

#include <cstring>

#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/OffscreenTarget.h"
#include "tessera/vulkan/RenderPass.h"
#include "tessera/vulkan/Transfer.h"

namespace tessera::app {

Result<std::unique_ptr<HeadlessPanel>> HeadlessPanel::create(vk::Device& device, uint32_t width,
                                                             uint32_t height, double frameSeconds) {
    std::unique_ptr<HeadlessPanel> p(new HeadlessPanel());
    p->m_device = &device;
    p->m_width = width;
    p->m_height = height;
    vk::ImageDesc desc;
    desc.extent = {width, height};
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    TESSERA_TRY(p->m_image, vk::createImage(device, desc, "headless panel image"));
    vk::RenderPassDesc pass;
    pass.colourLoad = VK_ATTACHMENT_LOAD_OP_LOAD;
    pass.colourInitialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    pass.colourFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    TESSERA_TRY(p->m_pass, vk::createRenderPass(device, pass, "headless panel pass"));
    const VkImageView view = p->m_image.view.get();
    TESSERA_TRY(p->m_framebuffer, vk::createFramebuffer(device, p->m_pass.get(), {&view, 1},
                                                        {width, height}, "headless panel framebuffer"));
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 4;
    TESSERA_TRY(p->m_upload, vk::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                              vk::MemoryUsage::Upload, "headless panel upload"));
    TESSERA_TRY(p->m_readback, vk::createBuffer(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                vk::MemoryUsage::Readback, "headless panel readback"));
    TESSERA_TRY(p->m_ui, ui::ImGuiLayer::create(device, nullptr, p->m_pass.get(), 2));
    p->m_ui->setDisplaySize(width, height, frameSeconds);
    return p;
}

Status HeadlessPanel::drawOver(std::vector<uint8_t>& pixels, const ui::PanelInput& input,
                               ui::PanelState& state) {
    const size_t bytes = size_t(m_width) * m_height * 4;
    if (pixels.size() != bytes)
        return makeError("headless panel: a {}-byte frame for a {}x{} image", pixels.size(), m_width,
                         m_height);
    std::memcpy(m_upload.mapped(), pixels.data(), bytes);
    TESSERA_CHECK(vk::flushMapped(*m_device, m_upload.allocation));
    if (!m_laidOut) {
        m_ui->beginFrame();
        (void)ui::drawDebugPanel(input, state);
        m_ui->discardFrame();
        m_laidOut = true;
    }
    m_ui->beginFrame();
    (void)ui::drawDebugPanel(input, state);  // nothing to act on in headless output
    TESSERA_CHECK(vk::submitOnce(*m_device, [&](VkCommandBuffer cmd) -> Status {
        vk::recordImageUpload(cmd, m_upload.get(), 0, m_image, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        // The upload's writes before the pass loads the attachment.
        vk::memoryBarrier(cmd, {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT},
                          {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT});
        VkRenderPassBeginInfo begin{};
        begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
        begin.renderPass = m_pass.get();
        begin.framebuffer = m_framebuffer.get();
        begin.renderArea = {{0, 0}, {m_width, m_height}};
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        vk::setViewportAndScissor(cmd, {m_width, m_height});
        m_ui->render(cmd);
        vkCmdEndRenderPass(cmd);
        vk::recordImageReadback(cmd, m_image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                 VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT},
                                m_readback.get(), 0);
        return {};
    }));
    TESSERA_CHECK(vk::invalidateMapped(*m_device, m_readback.allocation));
    std::memcpy(pixels.data(), m_readback.mapped(), bytes);
    return {};
}

}  // namespace tessera::app
