#include "FakeRenderer.h"

#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Device.h"

namespace tessera::app::test {

FakeRenderer::FakeRenderer(vk::Device& device, std::filesystem::path heldOutImage) : m_device(&device) {
    for (int i = 0; i < 3; ++i) {
        const ibr::Intrinsics in{100, 100, 80, 60, 160, 120};
        const Eigen::Vector3d centre(i, 0, 0);
        m_views.push_back({"view_" + std::to_string(i), ibr::Camera(in, Eigen::Matrix3d::Identity(), -centre)});
    }
    const ibr::Intrinsics in{50, 50, 40, 30, 80, 60};
    const std::filesystem::path inCapture = heldOutImage.filename();
    m_tests.push_back({"held_out", std::move(heldOutImage), inCapture,
                       ibr::Camera(in, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.5, 0, 0)), {}, {}});
    m_stats.viewsUsed.fill(-1);
    for (int i = 0; i < 3; ++i) m_stats.viewsUsed[size_t(i)] = i;
    m_stats.superpixelsDrawn = {10, 20, 30};
    m_stats.residentViews = 3;
}

Status FakeRenderer::recordFrame(VkCommandBuffer cmd, const ibr::Camera& camera, const renderer::RenderSettings&) {
    const VkExtent2D extent{static_cast<uint32_t>(camera.width()), static_cast<uint32_t>(camera.height())};
    if (!m_output.get() || m_output.desc.extent.width != extent.width || m_output.desc.extent.height != extent.height) {
        vk::ImageDesc desc;
        desc.extent = extent;
        desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        TESSERA_TRY(m_output, vk::createImage(*m_device, desc, "fake output"));
    }
    vk::transitionImage(cmd, m_output.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkClearColorValue colour{};
    for (int c = 0; c < 3; ++c) colour.float32[c] = kSceneRgb[c] / 255.0f;
    colour.float32[3] = 1;
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, m_output.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
    vk::transitionImage(cmd, m_output.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    return {};
}

Result<std::vector<uint8_t>> FakeRenderer::renderToPixels(const ibr::Camera& camera, const renderer::RenderSettings&) {
    return pixelsFor(camera);
}

std::vector<uint8_t> FakeRenderer::pixelsFor(const ibr::Camera& camera) {
    const int w = camera.width(), h = camera.height();
    std::vector<uint8_t> pixels(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    // Red follows the camera's x so frames along a path differ.
    const auto red = static_cast<uint8_t>(std::clamp(camera.centre().x() * 100.0, 0.0, 255.0));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint8_t* p = &pixels[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4];
            p[0] = red;
            p[1] = static_cast<uint8_t>(255 * x / std::max(1, w - 1));
            p[2] = static_cast<uint8_t>(255 * y / std::max(1, h - 1));
            p[3] = 255;
        }
    return pixels;
}

Result<std::unique_ptr<renderer::Renderer>> openFake(vk::Device& device, const std::filesystem::path&,
                                                     const renderer::RendererOptions&) {
    return std::unique_ptr<renderer::Renderer>(new FakeRenderer(device));
}

}  // namespace tessera::app::test
