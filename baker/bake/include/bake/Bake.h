#pragma once
// The whole bake: import -> superpixels -> depth samples -> depth synthesis -> geometry ->
// selection -> pack, with a progress bar per stage and the time of each.

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bake/GroundTruthReport.h"
#include "bake/LabelTable.h"
#include "import/CaptureImport.h"
#include "shard/Shard.h"
#include "stages/DepthSamples.h"
#include "stages/DepthSynthesis.h"
#include "stages/Geometry.h"
#include "stages/Selection.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

struct BakeOptions {
    ImportOptions import;
    // regionSize 0: the size the capture's depth supports, chosen by the bake
    // (bake/SuperpixelScale.h) and recorded in the package as the size used.
    SuperpixelOptions superpixels{.regionSize = 0};
    DepthSampleOptions depthSamples;
    DepthSynthesisOptions synthesis;
    GeometryOptions geometry;
    SelectionOptions selection;

    // Everything above as JSON, recorded in the package metadata.
    nlohmann::json toJson() const;
};

struct StageTime {
    std::string stage;
    double seconds = 0;
};

struct BakeReport {
    std::vector<StageTime> stages;
    double totalSeconds = 0;
    int superpixelSize = 0;        // the SLIC region size baked with
    std::string superpixelScale;   // how it was chosen, where the options left it to the bake
    size_t views = 0;     // views baked into the package
    size_t computed = 0;  // views whose superpixels and geometry were computed (a shard's and their neighbours)
    std::optional<ShardSpec> shard;
    // Memory: the budget, the most view data resident at once (states and encoded views
    // waiting for the package), the largest view's, the process's peak resident set.
    uint64_t memoryBudget = 0;
    uint64_t peakResidentBytes = 0;
    uint64_t largestViewBytes = 0;
    uint64_t spilledBytes = 0;  // decided views that waited for the package in the temporary file
    uint64_t peakRssBytes = 0;
    size_t computations = 0;  // view states computed (a view dropped over the budget is computed again)
    size_t recomputed = 0;
    size_t heldOut = 0;
    uint64_t points = 0;
    uint64_t packageBytes = 0;
    double megapixels = 0;  // input pixels baked, in millions
    // Per view: superpixels per label (FPLAN, PLAN, SWARP).
    std::vector<std::array<uint32_t, kLabelCount>> labelCounts;  // per view, per label
    std::vector<std::string> viewNames;
    // Per view: what depth synthesis did with its superpixels.
    std::vector<SynthesisCounts> synthesis;
    // Synthetic captures: labels against the ground-truth classes.
    std::optional<LabelConfusion> confusion;
};

// How a bake runs, as opposed to what it computes (BakeOptions): nothing here changes the
// package's bytes, so none of it is recorded in the package.
struct BakeRun {
    std::optional<ShardSpec> shard;  // only that shard's views, into a shard package (Shard.h)
    uint64_t memoryBudget = 0;       // bytes of view data kept resident; 0: defaultMemoryBudget()
    // Decided views waiting for those before them in the package kept in memory at most
    // (PackStream); beyond, in a temporary file beside the package.
    uint64_t maxPendingBytes = uint64_t{256} << 20;
};

// Bakes the capture at `capturePath` into the package `outPath` (written atomically: on any
// error nothing is left at outPath). Views are worked through one at a time in a spatially
// coherent order: a view's superpixels, samples, synthesis and geometry are computed when a
// decision first needs them (its own or a neighbour's) and dropped when no later decision
// does, or earlier, needed last first, when the view data would exceed the budget (computed
// again when needed: the same bytes); each view's chunks are written as soon as they are
// final. The package is byte-identical whatever the budget and the thread count.
Result<BakeReport> bakeCapture(const std::filesystem::path& capturePath,
                               const std::filesystem::path& outPath, const BakeOptions& options,
                               const BakeRun& run = {});

// The label table of a report (per label, mean ± standard deviation over the views of the
// share of superpixels: the paper's Table 1), and its stage times.
std::string formatLabelTable(const std::vector<std::array<uint32_t, kLabelCount>>& counts);
std::string formatStageTimes(const BakeReport& report);
// One line over the baked views: how many superpixels had no real depth sample, and what
// depth synthesis did with them (those left without depth are not drawn).
std::string formatSynthesisCounts(const BakeReport& report);

}  // namespace tessera::baker
