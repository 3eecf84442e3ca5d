#pragma once
// `tessera-bake densify`: quasi-dense points with visibility from a calibrated capture, on
// the CPU. Each view gets a plane-sweep depth map against its best neighbours; depths that
// other views do not confirm are dropped; the rest is fused into points with visibility
// lists and written to CAPTURE/dense/points.ply (+ .vis), which the bake imports.

#include <filesystem>
#include <optional>
#include <string>

#include "densify/ConsistencyFilter.h"
#include "densify/DepthAccuracy.h"
#include "densify/Fusion.h"
#include "densify/NeighbourSelection.h"
#include "densify/PlaneSweep.h"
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
    std::filesystem::path written;
};

Result<DensifySummary> runDensify(const DensifyOptions& options);

}  // namespace tessera::densify
