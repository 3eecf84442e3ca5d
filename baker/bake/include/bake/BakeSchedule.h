#pragma once
// The order in which a bake decides its views, and what each decision needs: the view and
// the views it is scored against. Pure bookkeeping, no image processing: the driver
// (Bake.cpp) asks it which views a step needs and when a view is needed next, computes
// what is missing and drops what no later step needs (or, over the memory budget, what is
// needed last: it is computed again then, with the same result).

#include <cstddef>
#include <vector>

namespace tessera::baker {

class BakeSchedule {
public:
    // order: the views to decide, in the order they are decided; neighbours[v]: the views v
    // is scored against (indices < viewCount).
    BakeSchedule(std::vector<size_t> order, const std::vector<std::vector<int>>& neighbours,
                 size_t viewCount);

    size_t steps() const { return m_order.size(); }
    size_t viewAt(size_t step) const { return m_order[step]; }
    // What deciding step's view reads: itself and its neighbours, sorted.
    const std::vector<size_t>& needsOf(size_t step) const { return m_needs[step]; }
    // The first step at or after `from` that needs view v; steps() when none does.
    size_t nextUse(size_t view, size_t from) const;
    // Every view some step needs, sorted.
    std::vector<size_t> neededViews() const;

private:
    std::vector<size_t> m_order;
    std::vector<std::vector<size_t>> m_needs;
    std::vector<std::vector<size_t>> m_uses;  // per view, the steps that need it, increasing
};

}  // namespace tessera::baker
