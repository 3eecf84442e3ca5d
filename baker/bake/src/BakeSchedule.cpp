#include "bake/BakeSchedule.h"

#include <algorithm>

namespace tessera::baker {

BakeSchedule::BakeSchedule(std::vector<size_t> order, const std::vector<std::vector<int>>& neighbours,
                           size_t viewCount)
    : m_order(std::move(order)), m_uses(viewCount) {
    for (size_t step = 0; step < m_order.size(); ++step) {
        const size_t j = m_order[step];
        std::vector<size_t> needs{j};
        for (int i : neighbours[j]) needs.push_back(static_cast<size_t>(i));
        std::sort(needs.begin(), needs.end());
        needs.erase(std::unique(needs.begin(), needs.end()), needs.end());
        for (size_t v : needs) m_uses[v].push_back(step);
        m_needs.push_back(std::move(needs));
    }
}

size_t BakeSchedule::nextUse(size_t view, size_t from) const {
    const auto& uses = m_uses[view];
    const auto it = std::lower_bound(uses.begin(), uses.end(), from);
    return it == uses.end() ? steps() : *it;
}

std::vector<size_t> BakeSchedule::neededViews() const {
    std::vector<size_t> out;
    for (size_t v = 0; v < m_uses.size(); ++v)
        if (!m_uses[v].empty()) out.push_back(v);
    return out;
}

}  // namespace tessera::baker
