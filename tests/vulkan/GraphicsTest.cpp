// The fullscreen triangle drawn into an offscreen target: every pixel holds its own
// texture coordinate, and the depth attachment and render pass validate cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <tessera/shaders/Shaders.h>

#include "VulkanFixture.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/FrameRing.h"
#include "tessera/vulkan/OffscreenTarget.h"
#include "tessera/vulkan/Pipelines.h"
#include "tessera/vulkan/Transfer.h"

namespace tessera::vk {
namespace {

class Graphics : public test::VulkanFixture {};

TEST_F(Graphics, FullscreenTriangleCoversTargetWithItsUvs) {
    OffscreenTargetDesc desc;
    desc.extent = {64, 48};
    auto target = OffscreenTarget::create(device(), desc, "fullscreen target");
    ASSERT_TRUE(target.ok()) << target.error().message;

    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 8};
    auto layout = createPipelineLayout(device(), {}, {&push, 1}, "fullscreen layout");
    ASSERT_TRUE(layout.ok());
    GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.vertexSpirv = shaders::fullscreen_vert;
    pipelineDesc.fragmentSpirv = shaders::fullscreen_uv_frag;
    pipelineDesc.layout = layout->get();
    pipelineDesc.renderPass = target->renderPass();
    pipelineDesc.depthTest = true;
    pipelineDesc.depthWrite = true;
    auto pipeline = createGraphicsPipeline(device(), pipelineDesc, "fullscreen uv");
    ASSERT_TRUE(pipeline.ok()) << pipeline.error().message;

    const float blueAlpha[2] = {0.2f, 1.0f};  // 0.2 * 255 = 51 exactly
    // Draw twice, the second frame over the first one's result, to check that the render
    // pass's dependencies order consecutive uses of the target.
    for (int frame = 0; frame < 2; ++frame) {
        auto drawn = submitOnce(device(), [&](VkCommandBuffer cmd) -> Status {
            target->begin(cmd, {1.0f, 0.0f, 1.0f, 1.0f});
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline->get());
            vkCmdPushConstants(cmd, layout->get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, 8, blueAlpha);
            vkCmdDraw(cmd, 3, 1, 0, 0);
            target->end(cmd);
            return {};
        });
        ASSERT_TRUE(drawn.ok()) << drawn.error().message;
    }

    auto pixels = readbackImage(device(), target->colour(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    const uint32_t w = desc.extent.width, h = desc.extent.height;
    ASSERT_EQ(pixels->size(), size_t(w) * h * 4);
    int worst = 0;
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const uint8_t* p = &(*pixels)[(size_t(y) * w + x) * 4];
            // Pixel centres: u = (x + 0.5) / w, v = (y + 0.5) / h (y down in Vulkan).
            const int r = static_cast<int>(std::lround((x + 0.5) / w * 255.0));
            const int g = static_cast<int>(std::lround((y + 0.5) / h * 255.0));
            worst = std::max({worst, std::abs(p[0] - r), std::abs(p[1] - g), std::abs(p[2] - 51),
                              std::abs(p[3] - 255)});
        }
    }
    // One step of UNORM8 rounding; the clear colour (255, 0, 255) would be far off.
    EXPECT_LE(worst, 1);

    // The same frame through the frame ring, read back in the same command buffer (the
    // per-frame headless path): identical bytes, and no validation message.
    auto frames = FrameRing::create(device());
    ASSERT_TRUE(frames.ok());
    auto readback = createBuffer(device(), pixels->size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 MemoryUsage::Readback, "frame readback");
    ASSERT_TRUE(readback.ok());
    auto frame = frames->begin();
    ASSERT_TRUE(frame.ok());
    target->begin(frame->cmd, {0.0f, 0.0f, 0.0f, 1.0f});
    vkCmdBindPipeline(frame->cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline->get());
    vkCmdPushConstants(frame->cmd, layout->get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, 8, blueAlpha);
    vkCmdDraw(frame->cmd, 3, 1, 0, 0);
    target->end(frame->cmd);
    recordImageReadback(frame->cmd, target->colour(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        layoutUsage(VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL), readback->get(), 0);
    ASSERT_TRUE(frames->submit().ok());
    ASSERT_TRUE(frames->waitAll().ok());
    ASSERT_TRUE(invalidateMapped(device(), readback->allocation).ok());
    const auto* bytes = static_cast<const uint8_t*>(readback->mapped());
    EXPECT_TRUE(std::equal(pixels->begin(), pixels->end(), bytes));
}

}  // namespace
}  // namespace tessera::vk
