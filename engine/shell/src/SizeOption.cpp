#include "tessera/shell/SizeOption.h"

#include <charconv>

namespace tessera::shell {

Result<std::pair<int, int>> parseSize(const std::string& text) {
    const size_t x = text.find('x');
    int w = 0, h = 0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (x == std::string::npos || std::from_chars(begin, begin + x, w).ptr != begin + x ||
        std::from_chars(begin + x + 1, end, h).ptr != end)
        return makeError("--size: expected WxH such as 1280x720, got '{}'", text);
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        return makeError("--size: {}x{} is outside 1..16384 pixels", w, h);
    return std::pair{w, h};
}

}  // namespace tessera::shell
