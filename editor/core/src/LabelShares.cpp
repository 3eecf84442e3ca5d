#include "tessera/editor/LabelShares.h"

#include <cmath>

namespace tessera::editor {

LabelShares computeLabelShares(const std::vector<std::vector<uint8_t>>& labels) {
    LabelShares out;
    size_t counted = 0;
    for (const auto& view : labels) {
        std::array<uint64_t, format::kLabelCount> counts{};
        for (uint8_t l : view)
            if (l < format::kLabelCount) ++counts[l];
        std::array<double, format::kLabelCount> percent{};
        for (size_t l = 0; l < percent.size(); ++l) {
            percent[l] = view.empty() ? 0.0 : 100.0 * double(counts[l]) / double(view.size());
            out.totalCount[l] += counts[l];
        }
        out.viewPercent.push_back(percent);
        if (view.empty()) continue;  // a view without superpixels has no shares
        ++counted;
        for (size_t l = 0; l < percent.size(); ++l) out.meanPercent[l] += percent[l];
    }
    if (counted == 0) return out;
    for (double& m : out.meanPercent) m /= double(counted);
    for (size_t v = 0; v < labels.size(); ++v) {
        if (labels[v].empty()) continue;
        for (size_t l = 0; l < format::kLabelCount; ++l) {
            const double d = out.viewPercent[v][l] - out.meanPercent[l];
            out.sdPercent[l] += d * d;
        }
    }
    // Sample standard deviation (n - 1), as the bake's label table; 0 for one view.
    for (double& s : out.sdPercent) s = counted > 1 ? std::sqrt(s / double(counted - 1)) : 0.0;
    return out;
}

}  // namespace tessera::editor
