#pragma once
// The statistics panel's numbers: the share of superpixels per label in each view and over
// views (mean and standard deviation of the per-view percentages, as the paper's Table 1
// and `tessera-bake info` report them). Recomputed from the labels being edited.

#include <array>
#include <cstdint>
#include <vector>

#include "tessera/format/ChunkLayouts.h"

namespace tessera::editor {

struct LabelShares {
    std::vector<std::array<double, format::kLabelCount>> viewPercent;  // per view
    std::array<double, format::kLabelCount> meanPercent{}, sdPercent{};  // over views
    std::array<uint64_t, format::kLabelCount> totalCount{};             // all superpixels
};

LabelShares computeLabelShares(const std::vector<std::vector<uint8_t>>& labels);

}  // namespace tessera::editor
