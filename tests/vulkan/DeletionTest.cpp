// Deferred destruction: resources dropped right after recording a command that uses them
// stay alive until their frame's fence has signalled (the validation layers would report
// destroying an object in use otherwise), and memory statistics come back to zero.
#include <gtest/gtest.h>

#include "VulkanFixture.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/FrameRing.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Transfer.h"

namespace tessera::vk {
namespace {

class Deletion : public test::VulkanFixture {};

TEST_F(Deletion, DroppingInUseResourcesIsDeferredToTheirFence) {
    auto frames = FrameRing::create(device());
    ASSERT_TRUE(frames.ok());
    const uint64_t baseline = device().memoryStats().bytesInUse;
    const uint32_t inFlight = device().framesInFlight();
    ASSERT_GE(inFlight, 2u);

    for (uint32_t i = 0; i < 3 * inFlight; ++i) {
        auto frame = frames->begin();
        ASSERT_TRUE(frame.ok());
        {
            auto buffer = createBuffer(device(), 1 << 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       MemoryUsage::GpuOnly, "short-lived buffer");
            ASSERT_TRUE(buffer.ok());
            vkCmdFillBuffer(frame->cmd, buffer->get(), 0, VK_WHOLE_SIZE, i);
            ImageDesc desc;
            desc.extent = {32, 32};
            desc.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
            auto image = createImage(device(), desc, "short-lived image");
            ASSERT_TRUE(image.ok());
            transitionImage(frame->cmd, image->get(), VK_IMAGE_ASPECT_COLOR_BIT,
                            VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
            const VkClearColorValue clear{{0.0f, 0.5f, 1.0f, 1.0f}};
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(frame->cmd, image->get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                 &clear, 1, &range);
            // Moving keeps one owner; the moved-from one is empty and retires nothing.
            Buffer moved = std::move(*buffer);
            EXPECT_FALSE(buffer->buffer);
            EXPECT_TRUE(moved.buffer);
        }  // dropped while the frame that uses them has not even been submitted
        EXPECT_GE(device().deletionQueue().pending(), 4u);  // buffer, image, 2 memories
        EXPECT_GT(device().memoryStats().bytesInUse, baseline);
        ASSERT_TRUE(frames->submit().ok());
    }
    // Steady state: at most the retirements of the frames still in flight are pending.
    EXPECT_LE(device().deletionQueue().pending(), size_t(4) * inFlight);
    ASSERT_TRUE(frames->waitAll().ok());
    ASSERT_TRUE(device().waitIdle().ok());
    EXPECT_EQ(device().deletionQueue().pending(), 0u);
    EXPECT_EQ(device().memoryStats().bytesInUse, baseline);
}

}  // namespace
}  // namespace tessera::vk
