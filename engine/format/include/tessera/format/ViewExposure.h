#pragma once
// The views' exposures a package's metadata may carry ("exposure", docs/package-format.md):
// per view, in view order, its photo's exposure relative to the capture's, R, G, B, as the
// bake estimated them from the tracks. The renderer divides them out where it compares the
// views' colours (renderer ViewInfo::exposure).

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "tessera/core/Result.h"

namespace tessera::format {

using ViewExposure = std::array<float, 3>;  // R, G, B

// The bake keeps them within a factor 4 of the capture's; far outside that it is not an
// exposure, and a package that says so is refused.
inline constexpr double kMinExposure = 1.0 / 16.0;
inline constexpr double kMaxExposure = 16.0;

// The exposures of `viewCount` views from package metadata, checked as untrusted input: an
// error naming `packageName` (and the view) unless "exposure" is an array of one
// [R, G, B] of numbers within [kMinExposure, kMaxExposure] per view. Without the key (a
// package whose bake did not estimate them): every view {1, 1, 1}.
Result<std::vector<ViewExposure>> viewExposures(const nlohmann::json& metadata, size_t viewCount,
                                                std::string_view packageName);

}  // namespace tessera::format
