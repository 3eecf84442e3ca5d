#pragma once
// The paper's Table 1: mean and standard deviation over views of the percentage of
// superpixels given each label.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::baker {

struct LabelTable {
    std::array<double, 4> meanPercent{};  // FPLAN, PLAN, SWARP, MESH
    std::array<double, 4> sdPercent{};    // sample standard deviation over views
};

// counts: per view, superpixels per label (FPLAN, PLAN, SWARP, MESH).
LabelTable computeLabelTable(const std::vector<std::array<uint64_t, 4>>& counts);
std::string formatLabelTable(const LabelTable& table);

}  // namespace tessera::baker
