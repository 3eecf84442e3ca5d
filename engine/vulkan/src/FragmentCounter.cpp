#include "tessera/vulkan/FragmentCounter.h"

#include <cassert>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

Result<FragmentCounter> FragmentCounter::create(Device& device, uint32_t counters) {
    FragmentCounter counter;
    counter.m_device = &device;
    counter.m_counters = counters;
    counter.m_frames = device.framesInFlight();
    counter.m_written.assign(counter.m_frames, std::vector<bool>(counters, false));
    counter.m_supported = device.pipelineStatisticsEnabled() && counters > 0;
    if (!counter.m_supported) return counter;

    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    info.queryCount = counter.m_frames * counters;
    info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
    VkQueryPool pool = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateQueryPool, device.handle(), &info, nullptr, &pool);
    counter.m_pool = Owned<VkQueryPool>(device, pool, "fragment counter queries");
    return counter;
}

Result<std::vector<std::optional<uint64_t>>> FragmentCounter::read(uint32_t slot) {
    assert(slot < m_frames);
    std::vector<std::optional<uint64_t>> counts(m_counters);
    if (!m_supported) return counts;
    for (uint32_t c = 0; c < m_counters; ++c) {
        if (!m_written[slot][c]) continue;
        uint64_t fragments = 0;
        // The slot's fence has signalled, so WAIT returns at once.
        TESSERA_VK_CHECK(vkGetQueryPoolResults, m_device->handle(), m_pool.get(), query(slot, c),
                         1, sizeof(fragments), &fragments, sizeof(uint64_t),
                         VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        counts[c] = fragments;
    }
    return counts;
}

void FragmentCounter::beginFrame(VkCommandBuffer cmd, uint32_t slot) {
    assert(slot < m_frames);
    m_slot = slot;
    m_written[slot].assign(m_counters, false);
    if (!m_supported) return;
    vkCmdResetQueryPool(cmd, m_pool.get(), query(slot, 0), m_counters);
}

void FragmentCounter::begin(VkCommandBuffer cmd, uint32_t counter) {
    assert(counter < m_counters);
    if (!m_supported) return;
    vkCmdBeginQuery(cmd, m_pool.get(), query(m_slot, counter), 0);
}

void FragmentCounter::end(VkCommandBuffer cmd, uint32_t counter) {
    assert(counter < m_counters);
    if (!m_supported) return;
    vkCmdEndQuery(cmd, m_pool.get(), query(m_slot, counter));
    m_written[m_slot][counter] = true;
}

}  // namespace tessera::vk
