// GPU timestamps: a pass around real work reports a positive, plausible time, read back
// when its frame slot comes round again.
#include <gtest/gtest.h>

#include <iostream>

#include "VulkanFixture.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/FrameRing.h"
#include "tessera/vulkan/GpuTimer.h"
#include "tessera/vulkan/Memory.h"

namespace tessera::vk {
namespace {

class Timestamps : public test::VulkanFixture {};

TEST_F(Timestamps, PassTimesArePlausible) {
    auto timer = GpuTimer::create(device(), 2);
    ASSERT_TRUE(timer.ok()) << timer.error().message;
    if (!timer->supported()) GTEST_SKIP() << "the queue has no timestamp support";
    EXPECT_DOUBLE_EQ(timer->ticksToMs(0, 0), 0.0);

    auto frames = FrameRing::create(device());
    ASSERT_TRUE(frames.ok());
    auto buffer = createBuffer(device(), 16u << 20, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUsage::GpuOnly, "timed fill");
    ASSERT_TRUE(buffer.ok());

    std::vector<double> measured;
    const uint32_t total = 2 * frames->framesInFlight() + 1;
    for (uint32_t i = 0; i < total; ++i) {
        auto frame = frames->begin();
        ASSERT_TRUE(frame.ok());
        auto times = timer->read(frame->slot);  // the slot's previous frame, if any
        ASSERT_TRUE(times.ok()) << times.error().message;
        if (i >= frames->framesInFlight()) {
            ASSERT_TRUE((*times)[0].has_value());
            EXPECT_FALSE((*times)[1].has_value());  // pass 1 is never recorded
            measured.push_back(*(*times)[0]);
        }
        timer->beginFrame(frame->cmd, frame->slot);
        timer->begin(frame->cmd, 0);
        if (i > 0)  // the previous frame's fill finishes before this one overwrites it
            bufferBarrier(frame->cmd, buffer->get(),
                          {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT},
                          {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT});
        vkCmdFillBuffer(frame->cmd, buffer->get(), 0, VK_WHOLE_SIZE, i);
        timer->end(frame->cmd, 0);
        ASSERT_TRUE(frames->submit().ok());
    }
    ASSERT_TRUE(frames->waitAll().ok());
    ASSERT_FALSE(measured.empty());
    std::cout << "16 MiB fill on " << device().info().name << ": " << measured.front()
              << " ms (timestamp period " << device().properties().limits.timestampPeriod << " ns, "
              << device().timestampValidBits() << " valid bits)\n";
    for (double ms : measured) {
        EXPECT_GT(ms, 0.0);     // filling 16 MiB takes some time on any device
        EXPECT_LT(ms, 5000.0);  // and not seconds, even on a loaded CPU device
    }
}

}  // namespace
}  // namespace tessera::vk
