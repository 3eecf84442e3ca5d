#pragma once
// Content hashes (xxHash3, 64 bit): chunk integrity in packages, settings fingerprints.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace tessera {

uint64_t hash64(std::span<const std::byte> bytes, uint64_t seed = 0);
uint64_t hash64(std::string_view text, uint64_t seed = 0);

}  // namespace tessera
