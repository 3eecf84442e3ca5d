#include "tessera/format/ViewExposure.h"

#include <cmath>

namespace tessera::format {

Result<std::vector<ViewExposure>> viewExposures(const nlohmann::json& metadata, size_t viewCount,
                                                std::string_view packageName) {
    std::vector<ViewExposure> out(viewCount, ViewExposure{1.0f, 1.0f, 1.0f});
    if (!metadata.is_object() || !metadata.contains("exposure")) return out;
    const nlohmann::json& list = metadata.at("exposure");
    if (!list.is_array() || list.size() != viewCount)
        return makeError("{}: bad exposure metadata: {} entries for {} views", packageName,
                         list.is_array() ? list.size() : 0, viewCount);
    for (size_t v = 0; v < viewCount; ++v) {
        const nlohmann::json& e = list[v];
        bool usable = e.is_array() && e.size() == 3;
        for (size_t c = 0; usable && c < 3; ++c) {
            usable = e[c].is_number();
            const double x = usable ? e[c].get<double>() : 0.0;
            usable = usable && std::isfinite(x) && x >= kMinExposure && x <= kMaxExposure;
            if (usable) out[v][c] = static_cast<float>(x);
        }
        if (!usable) {
            std::string shown = e.dump();
            if (shown.size() > 80) shown = shown.substr(0, 77) + "...";
            return makeError("{}: bad exposure metadata for view {}: {} (want [R, G, B] within [{}, {}])",
                             packageName, v, shown, kMinExposure, kMaxExposure);
        }
    }
    return out;
}

}  // namespace tessera::format
