#pragma once
// The paper's Table 1: mean and standard deviation over views of the percentage of
// superpixels given each label.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::baker {

struct LabelTable {
    std::array<double, 3> meanPercent{};  // FPLAN, PLAN, SWARP
    std::array<double, 3> sdPercent{};    // sample standard deviation over views
};

// counts: per view, superpixels per label (FPLAN, PLAN, SWARP).
LabelTable computeLabelTable(const std::vector<std::array<uint64_t, 3>>& counts);
std::string formatLabelTable(const LabelTable& table);

}  // namespace tessera::baker
