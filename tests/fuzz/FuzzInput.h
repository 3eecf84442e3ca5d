#pragma once
// How the fuzz targets cut one libFuzzer input into the several files a format spans.
// Text formats are joined with NUL bytes (which no text file of theirs holds), binary ones
// lead with little-endian uint32 sizes; both are easy to write by hand or with a script, so
// the seed corpora under corpus/ are real files glued together (see corpus/README.md).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <vector>

namespace tessera::fuzz {

// `count` parts split at NUL bytes; missing parts are empty, the last takes the rest.
inline std::vector<std::string_view> splitAtNul(const uint8_t* data, size_t size, size_t count) {
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    std::vector<std::string_view> parts;
    while (parts.size() + 1 < count) {
        const size_t nul = rest.find('\0');
        if (nul == std::string_view::npos) break;
        parts.push_back(rest.substr(0, nul));
        rest.remove_prefix(nul + 1);
    }
    parts.push_back(rest);
    parts.resize(count);
    return parts;
}

// `count` parts: count - 1 uint32 sizes first, each clamped to the bytes left; the last part
// takes the rest.
inline std::vector<std::span<const std::byte>> splitSized(const uint8_t* data, size_t size,
                                                          size_t count) {
    std::span<const std::byte> rest(reinterpret_cast<const std::byte*>(data), size);
    std::vector<uint32_t> sizes(count - 1, 0);
    for (uint32_t& s : sizes) {
        if (rest.size() < 4) break;
        std::memcpy(&s, rest.data(), 4);
        rest = rest.subspan(4);
    }
    std::vector<std::span<const std::byte>> parts;
    for (uint32_t s : sizes) {
        const size_t n = std::min<size_t>(s, rest.size());
        parts.push_back(rest.first(n));
        rest = rest.subspan(n);
    }
    parts.push_back(rest);
    return parts;
}

}  // namespace tessera::fuzz
