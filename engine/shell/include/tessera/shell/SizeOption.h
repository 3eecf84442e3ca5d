#pragma once
// The WxH value of a --size option (an output or window size in pixels).

#include <string>
#include <utility>

#include "tessera/core/Result.h"

namespace tessera::shell {

// "1280x720" -> {1280, 720}, each side 1..16384; errors name the option.
Result<std::pair<int, int>> parseSize(const std::string& text);

}  // namespace tessera::shell
