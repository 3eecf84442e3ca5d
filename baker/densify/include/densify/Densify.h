#pragma once
// `tessera-bake densify`: quasi-dense points with visibility from a calibrated capture, on
// the CPU. Each view gets a plane-sweep depth map against its best neighbours; depths that
// other views do not confirm are dropped; the rest is fused into points with visibility
// lists and written to CAPTURE/dense/points.ply (+ .vis), which the bake imports. The views
// stream (ViewStream.h): a view's image and maps are resident only while a view that reads
// them is still to be done, within a memory budget.

#include <filesystem>
#include <optional>
#include <string>

#include "densify/ConsistencyFilter.h"
#include "densify/DepthAccuracy.h"
#include "densify/Fusion.h"
#include "densify/NeighbourSelection.h"
#include "densify/PlaneSweep.h"
#include "shard/Shard.h"
#include "tessera/core/Result.h"

namespace tessera::densify {

struct DensifyOptions {
    std::filesystem::path capture;
    std::filesystem::path out;  // empty: CAPTURE/dense/points.ply
    int maxSize = 800;          // working resolution: long side in pixels (0: full size)
    // Views left out of the stereo (the bake's --holdout policy), so that evaluation on
    // held-out photos stays honest.
    std::string holdout = "none";
    NeighbourOptions neighbours;
    SweepOptions sweep;
    ConsistencyOptions consistency;
    FusionOptions fusion;
    // Sharded densify: a shard computes the raw depth maps of its views (and keeps those
    // already there from an earlier run with the same key), writing each to
    // CAPTURE/dense/depth/ (DepthMapFile.h), and writes no points; --fuse then reads every
    // view's map and fuses them into the points a single-process densify writes, byte for
    // byte. The views are cut into shards as the bake's are (pipeline/SpatialOrder.h).
    std::optional<baker::ShardSpec> shard;
    bool fuse = false;
    // Bytes of view data (images, depth maps) kept resident at most (0: half the machine's
    // RAM, as the bake's); over it, what is needed last is dropped and computed again when
    // needed. The points do not depend on it, nor on the thread count.
    uint64_t memoryBudget = 0;
    // Views fused per step at most (0: four per worker thread): what is computed in parallel.
    size_t blockViews = 0;
};

struct DensifySummary {
    size_t views = 0;
    double megapixels = 0;           // of the original images used
    size_t sparsePoints = 0;         // model points
    size_t sparseObservations = 0;   // over the views used
    size_t densePoints = 0;
    size_t denseObservations = 0;
    double medianReprojectionError = 0;  // original pixels
    double seconds = 0;
    double sweepSeconds = 0;
    std::optional<DepthAccuracy> rawAccuracy;       // synthetic captures: before filtering
    std::optional<DepthAccuracy> filteredAccuracy;  // and after
    std::filesystem::path written;  // the PLY; a shard's depth map folder
    size_t shardViews = 0;          // a shard's own views
    // Memory: the budget, the most view data resident at once (images, depth maps, fusion
    // masks) and of it the depth maps, one view's worth, the maps swept (or read) and of
    // those computed again after a drop over the budget (raw or filtered).
    uint64_t memoryBudget = 0;
    uint64_t peakResidentBytes = 0;
    uint64_t peakDepthMapBytes = 0;
    uint64_t largestViewBytes = 0;
    size_t sweeps = 0;
    size_t recomputed = 0;
    uint64_t importRssBytes = 0;  // the process's peak resident set when the capture is imported
};

Result<DensifySummary> runDensify(const DensifyOptions& options);

}  // namespace tessera::densify
