#pragma once
// A stand-in renderer for the viewer's tests (tests only, never the real renderer): three
// views on a line, an output image cleared to a colour that depends on the camera, and
// renderToPixels() filling a gradient on the CPU. Enough to drive the whole program.

#include <memory>

#include "tessera/renderer/Renderer.h"
#include "tessera/vulkan/Memory.h"

namespace tessera::app::test {

class FakeRenderer : public renderer::Renderer {
public:
    // heldOutImage: the photo the held-out camera records (--eval reads it).
    explicit FakeRenderer(vk::Device& device, std::filesystem::path heldOutImage = "held_out.png");

    const std::vector<renderer::ViewInfo>& views() const override { return m_views; }
    const std::vector<renderer::TestCamera>& testCameras() const override { return m_tests; }
    int viewsPerFrame() const override { return 4; }
    std::vector<std::string> failedViews() const override { return {"view_x: fake decode failure"}; }
    void prefetch(const ibr::Camera&) override {}
    Status waitForViews(const ibr::Camera&) override { return {}; }
    Status recordFrame(VkCommandBuffer cmd, const ibr::Camera& camera,
                       const renderer::RenderSettings& settings) override;
    VkImage outputImage() const override { return m_output.get(); }
    VkImageView outputView() const override { return m_output.view.get(); }
    renderer::FrameStats lastStats() const override { return m_stats; }
    Result<std::vector<uint8_t>> renderToPixels(const ibr::Camera& camera,
                                                const renderer::RenderSettings& settings) override;

    // The colour recordFrame() clears to (what a screenshot must show outside the panel).
    static constexpr uint8_t kSceneRgb[3] = {40, 160, 90};
    // What renderToPixels() gives for `camera` (any mode): red from the camera's x, a green
    // ramp left to right and a blue ramp top to bottom.
    static std::vector<uint8_t> pixelsFor(const ibr::Camera& camera);

private:
    vk::Device* m_device;
    std::vector<renderer::ViewInfo> m_views;
    std::vector<renderer::TestCamera> m_tests;
    vk::Image m_output;
    renderer::FrameStats m_stats;
};

// The factory tessera::app::runViewer takes.
Result<std::unique_ptr<renderer::Renderer>> openFake(vk::Device& device, const std::filesystem::path& package,
                                                     const renderer::RendererOptions& options);

}  // namespace tessera::app::test
