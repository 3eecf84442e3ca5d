#include "tessera/vulkan/GpuTimer.h"

#include <cassert>

#include "tessera/vulkan/Device.h"

namespace tessera::vk {

Result<GpuTimer> GpuTimer::create(Device& device, uint32_t maxPasses) {
    GpuTimer timer;
    timer.m_maxPasses = maxPasses;
    const uint32_t bits = device.timestampValidBits();
    const float period = device.properties().limits.timestampPeriod;
    if (!(bits > 0 && period > 0.0f && maxPasses > 0)) return timer;
    timer.m_mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    timer.m_periodNs = period;
    TESSERA_TRY(timer.m_queries,
                SlotQueries::create(device, VK_QUERY_TYPE_TIMESTAMP, maxPasses, 2, 0, "gpu timer queries"));
    return timer;
}

Result<std::vector<std::optional<double>>> GpuTimer::read(uint32_t slot) {
    std::vector<std::optional<double>> ms(m_maxPasses);
    if (!m_queries) return ms;
    TESSERA_TRY(auto stamps, m_queries->read(slot));
    for (uint32_t pass = 0; pass < m_maxPasses; ++pass)
        if (stamps[pass]) ms[pass] = ticksToMs((*stamps[pass])[0], (*stamps[pass])[1]);
    return ms;
}

void GpuTimer::beginFrame(VkCommandBuffer cmd, uint32_t slot) {
    m_slot = slot;
    if (m_queries) m_queries->reset(cmd, slot);
}

void GpuTimer::begin(VkCommandBuffer cmd, uint32_t pass) {
    assert(pass < m_maxPasses);
    if (!m_queries) return;
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, m_queries->pool(), m_queries->query(m_slot, pass, 0));
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t pass) {
    assert(pass < m_maxPasses);
    if (!m_queries) return;
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, m_queries->pool(),
                        m_queries->query(m_slot, pass, 1));
    m_queries->markRecorded(m_slot, pass);
}

double GpuTimer::ticksToMs(uint64_t start, uint64_t stop) const {
    // Masked subtraction also handles a counter that wrapped between the two stamps.
    const uint64_t ticks = (stop - start) & m_mask;
    return static_cast<double>(ticks) * m_periodNs * 1e-6;
}

}  // namespace tessera::vk
