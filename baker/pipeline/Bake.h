#pragma once
// The whole bake: import -> superpixels -> depth samples -> depth synthesis -> geometry ->
// selection -> pack, with a progress bar per stage and the time of each.

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/CaptureImport.h"
#include "pipeline/Geometry.h"
#include "pipeline/GroundTruthReport.h"
#include "pipeline/LabelTable.h"
#include "pipeline/Selection.h"
#include "pipeline/Shard.h"
#include "stages/DepthSamples.h"
#include "stages/DepthSynthesis.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

struct BakeOptions {
    ImportOptions import;
    SuperpixelOptions superpixels;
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
    size_t views = 0;     // views baked into the package
    size_t computed = 0;  // views whose superpixels and geometry were computed (a shard's and their neighbours)
    std::optional<ShardSpec> shard;
    size_t heldOut = 0;
    uint64_t points = 0;
    uint64_t packageBytes = 0;
    double megapixels = 0;  // input pixels baked, in millions
    // Per view: superpixels per label (FPLAN, PLAN, SWARP).
    std::vector<std::array<uint32_t, 3>> labelCounts;
    std::vector<std::string> viewNames;
    // Synthetic captures: labels against the ground-truth classes.
    std::optional<LabelConfusion> confusion;
};

// Bakes the capture at `capturePath` into the package `outPath` (written atomically: on any
// error nothing is left at outPath). With `shard`, only that shard's views, into a shard
// package (Shard.h).
Result<BakeReport> bakeCapture(const std::filesystem::path& capturePath,
                               const std::filesystem::path& outPath, const BakeOptions& options,
                               const std::optional<ShardSpec>& shard = std::nullopt);

// "FPLAN 36.6 ± 5.8 %"-style table of a report (the paper's Table 1) and stage times.
std::string formatLabelTable(const std::vector<std::array<uint32_t, 3>>& counts);
std::string formatStageTimes(const BakeReport& report);

}  // namespace tessera::baker
