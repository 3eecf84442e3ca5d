#pragma once
// A query pool split into frame slots, as GpuTimer and FragmentCounter use it: each slot holds
// `entries` entries of `perEntry` queries (a timestamp pair, one statistics query). It keeps
// which entries were recorded since the slot's reset, and reads their results when the slot
// comes round again (its fence has signalled), so that reading never stalls.

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

class SlotQueries {
public:
    static constexpr uint32_t kMaxPerEntry = 2;
    using Values = std::array<uint64_t, kMaxPerEntry>;

    // One pool of device.framesInFlight() slots; `statistics` only for
    // VK_QUERY_TYPE_PIPELINE_STATISTICS (one counter bit).
    static Result<SlotQueries> create(Device& device, VkQueryType type, uint32_t entries, uint32_t perEntry,
                                      VkQueryPipelineStatisticFlags statistics, std::string_view name);

    VkQueryPool pool() const { return m_pool.get(); }
    uint32_t entries() const { return m_entries; }
    // The pool index of query `index` (< perEntry) of `entry` in `slot`.
    uint32_t query(uint32_t slot, uint32_t entry, uint32_t index = 0) const {
        return (slot * m_entries + entry) * m_perEntry + index;
    }

    // Resets the slot's queries and marks its entries unrecorded; outside a render pass.
    void reset(VkCommandBuffer cmd, uint32_t slot);
    void markRecorded(uint32_t slot, uint32_t entry) { m_recorded[slot][entry] = true; }
    // Each entry's perEntry values from the last use of `slot` (empty for entries not
    // recorded then). Call after the slot's fence has signalled and before reset(slot).
    Result<std::vector<std::optional<Values>>> read(uint32_t slot) const;

private:
    Device* m_device = nullptr;
    Owned<VkQueryPool> m_pool;
    uint32_t m_entries = 0;
    uint32_t m_perEntry = 1;
    // Per slot and entry: recorded since the slot's last reset.
    std::vector<std::vector<bool>> m_recorded;
};

}  // namespace tessera::vk
