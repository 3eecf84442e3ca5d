#include "tessera/vulkan/SlotQueries.h"

#include <cassert>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {

Result<SlotQueries> SlotQueries::create(Device& device, VkQueryType type, uint32_t entries, uint32_t perEntry,
                                        VkQueryPipelineStatisticFlags statistics, std::string_view name) {
    assert(perEntry >= 1 && perEntry <= kMaxPerEntry && entries > 0);
    SlotQueries q;
    q.m_device = &device;
    q.m_entries = entries;
    q.m_perEntry = perEntry;
    q.m_recorded.assign(device.framesInFlight(), std::vector<bool>(entries, false));
    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = type;
    info.queryCount = device.framesInFlight() * entries * perEntry;
    info.pipelineStatistics = statistics;
    VkQueryPool pool = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateQueryPool, device.handle(), &info, nullptr, &pool);
    q.m_pool = Owned<VkQueryPool>(device, pool, name);
    return q;
}

void SlotQueries::reset(VkCommandBuffer cmd, uint32_t slot) {
    assert(slot < m_recorded.size());
    m_recorded[slot].assign(m_entries, false);
    vkCmdResetQueryPool(cmd, m_pool.get(), query(slot, 0), m_entries * m_perEntry);
}

Result<std::vector<std::optional<SlotQueries::Values>>> SlotQueries::read(uint32_t slot) const {
    assert(slot < m_recorded.size());
    std::vector<std::optional<Values>> values(m_entries);
    for (uint32_t e = 0; e < m_entries; ++e) {
        if (!m_recorded[slot][e]) continue;
        Values v{};
        // The slot's fence has signalled, so WAIT returns at once.
        TESSERA_VK_CHECK(vkGetQueryPoolResults, m_device->handle(), m_pool.get(), query(slot, e), m_perEntry,
                         sizeof(v), v.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        values[e] = v;
    }
    return values;
}

}  // namespace tessera::vk
