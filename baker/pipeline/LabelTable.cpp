#include "pipeline/LabelTable.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tessera::baker {

LabelTable computeLabelTable(const std::vector<std::array<uint64_t, 3>>& counts) {
    LabelTable table;
    const double n = static_cast<double>(counts.size());
    if (counts.empty()) return table;
    std::vector<std::array<double, 3>> percent;
    for (const auto& c : counts) {
        const double total = std::max<double>(1, static_cast<double>(c[0] + c[1] + c[2]));
        percent.push_back({100 * c[0] / total, 100 * c[1] / total, 100 * c[2] / total});
    }
    for (const auto& p : percent)
        for (size_t l = 0; l < 3; ++l) table.meanPercent[l] += p[l] / n;
    if (counts.size() > 1)
        for (size_t l = 0; l < 3; ++l) {
            double m2 = 0;
            for (const auto& p : percent) m2 += (p[l] - table.meanPercent[l]) * (p[l] - table.meanPercent[l]);
            table.sdPercent[l] = std::sqrt(m2 / (n - 1));
        }
    return table;
}

std::string formatLabelTable(const LabelTable& table) {
    std::string out = fmt::format("{:<26}{:>16}{:>16}{:>16}\n", "", "FPLAN", "PLAN", "SWARP");
    out += fmt::format("{:<26}", "% superpixels (mean ± sd)");
    for (size_t l = 0; l < 3; ++l)
        out += fmt::format("{:>16}", fmt::format("{:.2f} ± {:.2f}", table.meanPercent[l], table.sdPercent[l]));
    return out + "\n";
}

}  // namespace tessera::baker
