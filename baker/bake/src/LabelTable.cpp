#include "bake/LabelTable.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tessera/format/LabelColours.h"

namespace tessera::baker {

LabelTable computeLabelTable(const std::vector<std::array<uint64_t, 4>>& counts) {
    LabelTable table;
    const double n = static_cast<double>(counts.size());
    if (counts.empty()) return table;
    constexpr size_t labels = std::tuple_size_v<std::array<uint64_t, 4>>;
    std::vector<std::array<double, labels>> percent;
    for (const auto& c : counts) {
        const double total = std::max<double>(1, static_cast<double>(std::accumulate(c.begin(), c.end(), uint64_t{0})));
        std::array<double, labels> p{};
        for (size_t l = 0; l < labels; ++l) p[l] = 100 * static_cast<double>(c[l]) / total;
        percent.push_back(p);
    }
    for (const auto& p : percent)
        for (size_t l = 0; l < labels; ++l) table.meanPercent[l] += p[l] / n;
    if (counts.size() > 1)
        for (size_t l = 0; l < labels; ++l) {
            double m2 = 0;
            for (const auto& p : percent) m2 += (p[l] - table.meanPercent[l]) * (p[l] - table.meanPercent[l]);
            table.sdPercent[l] = std::sqrt(m2 / (n - 1));
        }
    return table;
}

std::string formatLabelTable(const LabelTable& table) {
    std::string out = fmt::format("{:<26}", "");
    for (const char* name : format::kLabelNames) out += fmt::format("{:>16}", name);
    out += fmt::format("\n{:<26}", "% superpixels (mean ± sd)");
    for (size_t l = 0; l < table.meanPercent.size(); ++l)
        out += fmt::format("{:>16}", fmt::format("{:.2f} ± {:.2f}", table.meanPercent[l], table.sdPercent[l]));
    return out + "\n";
}

}  // namespace tessera::baker
