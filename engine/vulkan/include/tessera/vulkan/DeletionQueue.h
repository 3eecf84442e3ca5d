#pragma once
// Deferred destruction: handles retired while frame slot s is being recorded are destroyed
// when slot s comes round again, i.e. after its fence has signalled. Fences signal in
// submission order on the one queue, so by then no earlier frame can use them either.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace tessera::vk {

struct RetiredHandle {
    VkObjectType type;
    uint64_t handle;
    uint64_t bytes;  // of a VkDeviceMemory
};

class DeletionQueue {
public:
    using Destroyer = std::function<void(const RetiredHandle&)>;

    DeletionQueue(uint32_t framesInFlight, Destroyer destroyer);

    uint32_t framesInFlight() const { return static_cast<uint32_t>(m_slots.size()); }
    // Thread-safe: streaming workers may drop resources.
    void retire(const RetiredHandle& handle);
    // Called once the fence of `slot` has signalled, before recording into it again:
    // destroys what was retired during that slot's last use and makes it current.
    void beginFrame(uint32_t slot);
    // Destroys everything (the caller has waited for the device to be idle).
    void flush();
    size_t pending() const;

private:
    mutable std::mutex m_mutex;
    std::vector<std::vector<RetiredHandle>> m_slots;
    uint32_t m_current = 0;
    Destroyer m_destroyer;
};

}  // namespace tessera::vk
