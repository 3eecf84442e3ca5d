#pragma once
// Multi-view geometric consistency: a pixel's depth is kept only when enough neighbours'
// depth maps agree with it (projecting it into the neighbour, reading the neighbour's depth
// there and projecting back lands within a pixel, and the depths agree).

#include <vector>

#include "densify/DepthMap.h"

namespace tessera::densify {

struct ConsistencyOptions {
    double maxReprojection = 1.0;     // working pixels, forward-backward
    double maxRelativeDepth = 0.01;   // |d_neighbour - d_projected| / d
    int minConsistentViews = 1;       // agreeing neighbours needed to keep a depth
};

// Where a reference pixel is seen by one neighbour that agrees with it.
struct Agreement {
    size_t view = 0;
    int x = 0, y = 0;  // the neighbour's pixel
};

// The neighbours of views[ref] that agree with its depth at (x, y) (empty if depth is 0).
std::vector<Agreement> agreeingViews(const std::vector<StereoView>& views,
                                     const std::vector<DepthMap>& maps, size_t ref, int x, int y,
                                     const ConsistencyOptions& options);

// views[v]'s map with the depths cleared that fewer than minConsistentViews neighbours agree
// with. Reads maps[v] and its neighbours' maps (the others may be empty: a streaming caller
// keeps only those).
DepthMap filterView(const std::vector<StereoView>& views, const std::vector<DepthMap>& maps, size_t v,
                    const ConsistencyOptions& options);

// filterView over every map. Reads the unfiltered maps, so the result does not depend on the
// view order.
std::vector<DepthMap> filterConsistent(const std::vector<StereoView>& views,
                                       const std::vector<DepthMap>& maps,
                                       const ConsistencyOptions& options);

}  // namespace tessera::densify
