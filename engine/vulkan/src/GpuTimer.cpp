#include "tessera/vulkan/GpuTimer.h"

#include <cassert>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

Result<GpuTimer> GpuTimer::create(Device& device, uint32_t maxPasses) {
    GpuTimer timer;
    timer.m_device = &device;
    timer.m_maxPasses = maxPasses;
    timer.m_frames = device.framesInFlight();
    timer.m_written.assign(timer.m_frames, std::vector<bool>(maxPasses, false));
    const uint32_t bits = device.timestampValidBits();
    const float period = device.properties().limits.timestampPeriod;
    timer.m_supported = bits > 0 && period > 0.0f && maxPasses > 0;
    if (!timer.m_supported) return timer;
    timer.m_mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    timer.m_periodNs = period;

    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = timer.m_frames * maxPasses * 2;
    VkQueryPool pool = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateQueryPool, device.handle(), &info, nullptr, &pool);
    timer.m_pool = Owned<VkQueryPool>(device, pool, "gpu timer queries");
    return timer;
}

uint32_t GpuTimer::query(uint32_t slot, uint32_t pass, bool stop) const {
    return (slot * m_maxPasses + pass) * 2 + (stop ? 1 : 0);
}

Result<std::vector<std::optional<double>>> GpuTimer::read(uint32_t slot) {
    assert(slot < m_frames);
    std::vector<std::optional<double>> ms(m_maxPasses);
    if (!m_supported) return ms;
    for (uint32_t pass = 0; pass < m_maxPasses; ++pass) {
        if (!m_written[slot][pass]) continue;
        uint64_t stamps[2] = {0, 0};
        // The slot's fence has signalled, so WAIT returns at once.
        TESSERA_VK_CHECK(vkGetQueryPoolResults, m_device->handle(), m_pool.get(),
                         query(slot, pass, false), 2, sizeof(stamps), stamps, sizeof(uint64_t),
                         VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        ms[pass] = ticksToMs(stamps[0], stamps[1]);
    }
    return ms;
}

void GpuTimer::beginFrame(VkCommandBuffer cmd, uint32_t slot) {
    assert(slot < m_frames);
    m_slot = slot;
    m_written[slot].assign(m_maxPasses, false);
    if (!m_supported) return;
    vkCmdResetQueryPool(cmd, m_pool.get(), query(slot, 0, false), m_maxPasses * 2);
}

void GpuTimer::begin(VkCommandBuffer cmd, uint32_t pass) {
    assert(pass < m_maxPasses);
    if (!m_supported) return;
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, m_pool.get(),
                        query(m_slot, pass, false));
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t pass) {
    assert(pass < m_maxPasses);
    if (!m_supported) return;
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, m_pool.get(),
                        query(m_slot, pass, true));
    m_written[m_slot][pass] = true;
}

double GpuTimer::ticksToMs(uint64_t start, uint64_t stop) const {
    // Masked subtraction also handles a counter that wrapped between the two stamps.
    const uint64_t ticks = (stop - start) & m_mask;
    return static_cast<double>(ticks) * m_periodNs * 1e-6;
}

}  // namespace tessera::vk
