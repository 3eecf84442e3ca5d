// Upload + readback round trips of buffers and images: blocking helpers, the staging ring,
// and the ring's dedicated-buffer fallback for uploads bigger than a frame's segment.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "VulkanFixture.h"
#include "tessera/vulkan/FrameRing.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/StagingRing.h"
#include "tessera/vulkan/Transfer.h"

namespace tessera::vk {
namespace {

std::vector<std::byte> pattern(size_t size, uint32_t seed) {
    std::vector<std::byte> bytes(size);
    uint32_t state = seed;
    for (auto& b : bytes) {
        state = state * 1664525u + 1013904223u;  // LCG: different bytes everywhere
        b = static_cast<std::byte>(state >> 24);
    }
    return bytes;
}

bool sameBytes(const std::vector<uint8_t>& a, const std::vector<std::byte>& b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(),
                      [](uint8_t x, std::byte y) { return x == static_cast<uint8_t>(y); });
}

constexpr StageAccess kTransferRead{VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT};
constexpr VkBufferUsageFlags kCopyUsage =
    VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

class Transfer : public test::VulkanFixture {};

TEST_F(Transfer, BlockingBufferAndImageRoundTrip) {
    auto buffer = createBuffer(device(), 3000, kCopyUsage, MemoryUsage::GpuOnly, "round trip");
    ASSERT_TRUE(buffer.ok());
    const auto data = pattern(1000, 1);
    ASSERT_TRUE(uploadBufferNow(device(), *buffer, 1000, data, kTransferRead).ok());
    auto back = readbackBuffer(device(), *buffer, 1000, 1000);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_TRUE(sameBytes(*back, data));

    auto overrun = uploadBufferNow(device(), *buffer, 2500, data, kTransferRead);
    ASSERT_FALSE(overrun.ok());
    EXPECT_NE(overrun.error().message.find("overruns"), std::string::npos);

    ImageDesc desc;
    desc.extent = {19, 7};
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    auto image = createImage(device(), desc, "round trip image");
    ASSERT_TRUE(image.ok());
    const auto texels = pattern(imageByteSize(desc), 2);
    ASSERT_TRUE(uploadImageNow(device(), *image, texels, VK_IMAGE_LAYOUT_UNDEFINED,
                               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
                    .ok());
    auto pixels = readbackImage(device(), *image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    EXPECT_TRUE(sameBytes(*pixels, texels));

    const auto wrongSize = pattern(10, 3);
    EXPECT_FALSE(uploadImageNow(device(), *image, wrongSize,
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
                     .ok());
}

TEST_F(Transfer, StagingRingUploadsAcrossFrames) {
    auto frames = FrameRing::create(device());
    ASSERT_TRUE(frames.ok());
    // Small segments: the 2 KiB image below does not fit and takes the dedicated path.
    auto ring = StagingRing::create(device(), 1024);
    ASSERT_TRUE(ring.ok()) << ring.error().message;

    auto buffer = createBuffer(device(), 4 * 256, kCopyUsage, MemoryUsage::GpuOnly, "ring dst");
    ASSERT_TRUE(buffer.ok());
    ImageDesc desc;
    desc.extent = {16, 32};  // 2048 bytes
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                 VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    auto image = createImage(device(), desc, "ring image");
    ASSERT_TRUE(image.ok());

    // Four frames, each rewriting a quarter of the buffer (two ring uploads per frame, so
    // the ring's offsets advance), and the last one also the image.
    std::vector<std::byte> expected(4 * 256);
    for (uint32_t i = 0; i < 4; ++i) {
        auto frame = frames->begin();
        ASSERT_TRUE(frame.ok());
        ring->beginFrame(frame->slot);
        const auto a = pattern(128, 10 + i);
        const auto b = pattern(128, 20 + i);
        ASSERT_TRUE(ring->uploadBuffer(frame->cmd, *buffer, i * 256, a, kTransferRead).ok());
        ASSERT_TRUE(ring->uploadBuffer(frame->cmd, *buffer, i * 256 + 128, b, kTransferRead).ok());
        std::copy(a.begin(), a.end(), expected.begin() + i * 256);
        std::copy(b.begin(), b.end(), expected.begin() + i * 256 + 128);
        EXPECT_EQ(ring->dedicatedThisFrame(), 0u);
        if (i == 3) {
            const auto texels = pattern(imageByteSize(desc), 99);
            ASSERT_TRUE(ring->uploadImage(frame->cmd, *image, texels, VK_IMAGE_LAYOUT_UNDEFINED,
                                          VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)
                            .ok());
            EXPECT_EQ(ring->dedicatedThisFrame(), 1u);
            ASSERT_TRUE(frames->submit().ok());
            ASSERT_TRUE(frames->waitAll().ok());
            auto pixels = readbackImage(device(), *image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
            ASSERT_TRUE(pixels.ok());
            EXPECT_TRUE(sameBytes(*pixels, texels));
        } else {
            ASSERT_TRUE(frames->submit().ok());
        }
    }
    auto back = readbackBuffer(device(), *buffer, 0, buffer->size);
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(sameBytes(*back, expected));
}

}  // namespace
}  // namespace tessera::vk
