#include "SourceSearch.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <utility>

namespace tessera::baker {

std::vector<std::vector<float>> adjacencyWeights(const SuperpixelResult& superpixels) {
    std::vector<std::vector<float>> weights(superpixels.neighbours.size());
    for (size_t a = 0; a < weights.size(); ++a) {
        const std::vector<int>& list = superpixels.neighbours[a];
        weights[a].reserve(list.size());
        for (int b : list)
            weights[a].push_back(chi2(superpixels.superpixels[a].histogram,
                                      superpixels.superpixels[static_cast<size_t>(b)].histogram));
    }
    return weights;
}

std::vector<int> histogramCandidates(const SuperpixelResult& superpixels, int target,
                                     const std::vector<int>& pool, int candidateCount,
                                     SourceSearchScratch& scratch) {
    const LabHistogram& h = superpixels.superpixels[static_cast<size_t>(target)].histogram;
    std::vector<std::pair<float, int>>& scored = scratch.scored;
    scored.clear();
    for (int id : pool)
        if (id != target)
            scored.emplace_back(chi2(h, superpixels.superpixels[static_cast<size_t>(id)].histogram),
                                id);
    const size_t keep = std::min(scored.size(), static_cast<size_t>(std::max(candidateCount, 0)));
    // Pairs compare by distance, then id: a total order, so the selection is deterministic.
    std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(keep),
                      scored.end());
    std::vector<int> out;
    out.reserve(keep);
    for (size_t i = 0; i < keep; ++i) out.push_back(scored[i].second);
    return out;
}

std::vector<int> shortestPathSources(const SuperpixelResult& superpixels,
                                     const std::vector<std::vector<float>>& weights, int target,
                                     const std::vector<int>& candidates,
                                     const SourceSearchParams& params,
                                     SourceSearchScratch& scratch) {
    const size_t n = superpixels.superpixels.size();
    if (scratch.distance.size() != n) {
        scratch.distance.assign(n, 0.0f);
        scratch.distanceStamp.assign(n, 0);
        scratch.candidateStamp.assign(n, 0);
        scratch.stamp = 0;
    }
    const int stamp = ++scratch.stamp;
    for (int c : candidates) scratch.candidateStamp[static_cast<size_t>(c)] = stamp;

    // A min-heap of (path cost, id) in the scratch storage: ties settle by id.
    std::vector<std::pair<float, int>>& heap = scratch.heap;
    heap.clear();
    const std::greater<std::pair<float, int>> later;
    auto relax = [&](int id, float cost) {
        const auto i = static_cast<size_t>(id);
        if (scratch.distanceStamp[i] == stamp && scratch.distance[i] <= cost) return;
        scratch.distanceStamp[i] = stamp;
        scratch.distance[i] = cost;
        heap.emplace_back(cost, id);
        std::push_heap(heap.begin(), heap.end(), later);
    };
    relax(target, 0.0f);

    std::vector<int> sources;
    int settled = 0;
    while (!heap.empty() && settled < params.maxSearchNodes &&
           static_cast<int>(sources.size()) < params.sourceCount) {
        std::pop_heap(heap.begin(), heap.end(), later);
        const auto [cost, id] = heap.back();
        heap.pop_back();
        const auto i = static_cast<size_t>(id);
        if (cost > scratch.distance[i]) continue;  // stale entry
        ++settled;
        // Dijkstra settles nodes in increasing cost, so the first candidates settled are
        // those with the smallest path cost.
        if (scratch.candidateStamp[i] == stamp) sources.push_back(id);
        const std::vector<int>& list = superpixels.neighbours[i];
        for (size_t k = 0; k < list.size(); ++k) relax(list[k], cost + weights[i][k]);
    }
    return sources;
}

}  // namespace tessera::baker
