#include "tessera/vulkan/DeletionQueue.h"

#include <cassert>

namespace tessera::vk {

DeletionQueue::DeletionQueue(uint32_t framesInFlight, Destroyer destroyer)
    : m_slots(framesInFlight), m_destroyer(std::move(destroyer)) {
    assert(framesInFlight > 0);
}

void DeletionQueue::retire(const RetiredHandle& handle) {
    std::lock_guard lock(m_mutex);
    m_slots[m_current].push_back(handle);
}

void DeletionQueue::beginFrame(uint32_t slot) {
    assert(slot < m_slots.size());
    std::vector<RetiredHandle> due;
    {
        std::lock_guard lock(m_mutex);
        due.swap(m_slots[slot]);
        m_current = slot;
    }
    for (const auto& handle : due) m_destroyer(handle);
}

void DeletionQueue::flush() {
    std::vector<RetiredHandle> due;
    {
        std::lock_guard lock(m_mutex);
        // Oldest slot first: the one after the current, ending with the current one.
        for (size_t i = 1; i <= m_slots.size(); ++i) {
            auto& slot = m_slots[(m_current + i) % m_slots.size()];
            due.insert(due.end(), slot.begin(), slot.end());
            slot.clear();
        }
    }
    for (const auto& handle : due) m_destroyer(handle);
}

size_t DeletionQueue::pending() const {
    std::lock_guard lock(m_mutex);
    size_t count = 0;
    for (const auto& slot : m_slots) count += slot.size();
    return count;
}

}  // namespace tessera::vk
