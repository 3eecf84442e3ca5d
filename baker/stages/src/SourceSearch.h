#pragma once
// The source search of depth synthesis (Chaurasia et al. 2013): histogram-nearest
// candidates, then the candidates with the smallest shortest-path cost over the superpixel
// adjacency graph. Internal to the depth synthesis stage.

#include "stages/Superpixels.h"

#include <utility>
#include <vector>

namespace tessera::baker {

// Chi2 weight of every adjacency edge, laid out like SuperpixelResult::neighbours.
std::vector<std::vector<float>> adjacencyWeights(const SuperpixelResult& superpixels);

// Reusable per-thread buffers, so a search costs only what it touches.
struct SourceSearchScratch {
    std::vector<float> distance;
    std::vector<int> distanceStamp;   // distance[i] is valid when distanceStamp[i] == stamp
    std::vector<int> candidateStamp;  // i is a candidate of the search with this stamp
    int stamp = 0;
    std::vector<std::pair<float, int>> heap;    // Dijkstra queue storage
    std::vector<std::pair<float, int>> scored;  // candidate ranking storage
};

struct SourceSearchParams {
    int candidateCount = 40;
    int sourceCount = 3;
    int maxSearchNodes = 600;
};

// The candidateCount members of pool (sample-bearing superpixels) nearest to target in
// histogram chi2, ties broken by id.
std::vector<int> histogramCandidates(const SuperpixelResult& superpixels, int target,
                                     const std::vector<int>& pool, int candidateCount,
                                     SourceSearchScratch& scratch);

// Up to sourceCount candidates, in increasing path cost from target (ties by id); fewer when
// the bounded search settles maxSearchNodes superpixels first.
std::vector<int> shortestPathSources(const SuperpixelResult& superpixels,
                                     const std::vector<std::vector<float>>& weights, int target,
                                     const std::vector<int>& candidates,
                                     const SourceSearchParams& params,
                                     SourceSearchScratch& scratch);

}  // namespace tessera::baker
