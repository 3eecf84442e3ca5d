#pragma once
// GPU time per pass from timestamp queries: each frame slot owns 2 queries per pass
// (SlotQueries). Times are read when the slot comes round again (its fence has signalled), so
// reading never stalls. Devices whose queue has no timestamp bits report supported() == false.

#include <vulkan/vulkan.h>

#include <optional>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/SlotQueries.h"

namespace tessera::vk {

class Device;

class GpuTimer {
public:
    static Result<GpuTimer> create(Device& device, uint32_t maxPasses);

    bool supported() const { return m_queries.has_value(); }
    uint32_t maxPasses() const { return m_maxPasses; }

    // The milliseconds of each pass recorded the last time `slot` was used (empty
    // optional for passes not recorded then). Call after the slot's fence has signalled
    // and before beginFrame(slot).
    Result<std::vector<std::optional<double>>> read(uint32_t slot);

    // Resets the slot's queries; record outside a render pass, before any begin/end.
    void beginFrame(VkCommandBuffer cmd, uint32_t slot);
    void begin(VkCommandBuffer cmd, uint32_t pass);
    void end(VkCommandBuffer cmd, uint32_t pass);

    // The elapsed ticks between two raw timestamps in ms (valid bits and period applied).
    double ticksToMs(uint64_t start, uint64_t stop) const;

private:
    std::optional<SlotQueries> m_queries;  // none where timestamps are not supported
    uint32_t m_maxPasses = 0;
    uint32_t m_slot = 0;
    uint64_t m_mask = ~0ull;
    double m_periodNs = 1.0;
};

}  // namespace tessera::vk
