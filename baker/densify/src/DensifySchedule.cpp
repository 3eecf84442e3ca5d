#include "densify/DensifySchedule.h"

#include <algorithm>
#include <cassert>

namespace tessera::densify {

DensifySchedule::DensifySchedule(const std::vector<std::vector<size_t>>& neighbours)
    : m_reads(neighbours.size()), m_readers(neighbours.size()) {
    for (size_t v = 0; v < neighbours.size(); ++v) {
        std::vector<size_t>& reads = m_reads[v];
        reads = neighbours[v];
        reads.push_back(v);
        std::sort(reads.begin(), reads.end());
        reads.erase(std::unique(reads.begin(), reads.end()), reads.end());
        for (size_t u : reads) {
            assert(u < neighbours.size());
            m_readers[u].push_back(v);  // v increases: each list stays sorted
        }
    }
}

size_t DensifySchedule::nextReader(size_t u, size_t from) const {
    const auto& readers = m_readers[u];
    const auto it = std::lower_bound(readers.begin(), readers.end(), from);
    return it == readers.end() ? views() : *it;
}

std::vector<size_t> DensifySchedule::readsOfAll(const std::vector<size_t>& of) const {
    std::vector<size_t> out;
    for (size_t v : of) out.insert(out.end(), m_reads[v].begin(), m_reads[v].end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace tessera::densify
