#pragma once
// Fragment shader invocations per pass, from pipeline statistics queries: how many fragments
// a pass shaded, so that overdraw (fragments per output pixel) can be measured rather than
// guessed. Like GpuTimer, each frame slot owns one query per counter (SlotQueries), and
// counts are read when the slot comes round again (its fence has signalled), so reading
// never stalls.
// Devices without the pipelineStatisticsQuery feature report supported() == false.
//
// Queries of one type cannot be active at once in a command buffer, so the counted ranges
// must not nest or overlap; a range begun outside a render pass ends outside one.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/SlotQueries.h"

namespace tessera::vk {

class Device;

class FragmentCounter {
public:
    static Result<FragmentCounter> create(Device& device, uint32_t counters);

    bool supported() const { return m_queries.has_value(); }
    uint32_t counters() const { return m_counters; }

    // The fragments each counter saw the last time `slot` was used (empty optional for
    // counters not recorded then). Call after the slot's fence has signalled and before
    // beginFrame(slot).
    Result<std::vector<std::optional<uint64_t>>> read(uint32_t slot);

    // Resets the slot's queries; record outside a render pass, before any begin/end.
    void beginFrame(VkCommandBuffer cmd, uint32_t slot);
    void begin(VkCommandBuffer cmd, uint32_t counter);
    void end(VkCommandBuffer cmd, uint32_t counter);

private:
    std::optional<SlotQueries> m_queries;  // none without pipeline statistics
    uint32_t m_counters = 0;
    uint32_t m_slot = 0;
};

}  // namespace tessera::vk
