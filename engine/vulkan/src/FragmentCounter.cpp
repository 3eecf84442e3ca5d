#include "tessera/vulkan/FragmentCounter.h"

#include <cassert>

#include "tessera/vulkan/Device.h"

namespace tessera::vk {

Result<FragmentCounter> FragmentCounter::create(Device& device, uint32_t counters) {
    FragmentCounter counter;
    counter.m_counters = counters;
    if (!(device.pipelineStatisticsEnabled() && counters > 0)) return counter;
    TESSERA_TRY(counter.m_queries,
                SlotQueries::create(device, VK_QUERY_TYPE_PIPELINE_STATISTICS, counters, 1,
                                    VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT,
                                    "fragment counter queries"));
    return counter;
}

Result<std::vector<std::optional<uint64_t>>> FragmentCounter::read(uint32_t slot) {
    std::vector<std::optional<uint64_t>> counts(m_counters);
    if (!m_queries) return counts;
    TESSERA_TRY(auto values, m_queries->read(slot));
    for (uint32_t c = 0; c < m_counters; ++c)
        if (values[c]) counts[c] = (*values[c])[0];
    return counts;
}

void FragmentCounter::beginFrame(VkCommandBuffer cmd, uint32_t slot) {
    m_slot = slot;
    if (m_queries) m_queries->reset(cmd, slot);
}

void FragmentCounter::begin(VkCommandBuffer cmd, uint32_t counter) {
    assert(counter < m_counters);
    if (!m_queries) return;
    vkCmdBeginQuery(cmd, m_queries->pool(), m_queries->query(m_slot, counter), 0);
}

void FragmentCounter::end(VkCommandBuffer cmd, uint32_t counter) {
    assert(counter < m_counters);
    if (!m_queries) return;
    vkCmdEndQuery(cmd, m_queries->pool(), m_queries->query(m_slot, counter));
    m_queries->markRecorded(m_slot, counter);
}

}  // namespace tessera::vk
