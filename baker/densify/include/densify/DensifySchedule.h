#pragma once
// What each step of a streaming densify reads, as pure bookkeeping (Densify.cpp does the
// work). Fusion fuses the views in index order (the points' order depends on it); fusing view
// v reads the filtered maps of v and its stereo neighbours, filtering view u reads the raw
// maps of u and its neighbours, and sweeping view w reads the images of w and its
// neighbours: one relation, "reads", at every level. A view's data is needed while a view
// that reads it is still to be computed; the driver drops it then, or earlier, needed last
// first, over the memory budget (computed again when needed: the same bytes).

#include <cstddef>
#include <vector>

namespace tessera::densify {

class DensifySchedule {
public:
    // neighbours[v]: the views v is matched against (indices < neighbours.size()).
    explicit DensifySchedule(const std::vector<std::vector<size_t>>& neighbours);

    size_t views() const { return m_reads.size(); }
    // v and its neighbours, sorted.
    const std::vector<size_t>& readsOf(size_t v) const { return m_reads[v]; }
    // The views whose reads hold u (u among them), sorted.
    const std::vector<size_t>& readersOf(size_t u) const { return m_readers[u]; }
    // The first reader of u at or after `from`; views() when none is.
    size_t nextReader(size_t u, size_t from) const;
    // The views read by any of `of`, sorted and unique.
    std::vector<size_t> readsOfAll(const std::vector<size_t>& of) const;

private:
    std::vector<std::vector<size_t>> m_reads;
    std::vector<std::vector<size_t>> m_readers;
};

}  // namespace tessera::densify
