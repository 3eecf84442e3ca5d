#pragma once
// Codec helpers shared by writer and reader (internal): zstd with exact, capped sizes and
// Draco for 2D warp meshes with order-preserving sequential encoding.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::format::detail {

std::vector<std::byte> zstdCompress(std::span<const std::byte> raw, int level);
// Decodes a single zstd frame that must declare exactly rawSize bytes and fill the whole
// input; rawSize has been capped by the caller.
Result<std::vector<std::byte>> zstdDecompress(std::span<const std::byte> stored, uint64_t rawSize);

Result<std::vector<std::byte>> dracoEncode(std::span<const std::array<float, 2>> vertices,
                                           std::span<const std::array<uint32_t, 3>> triangles,
                                           int positionBits);
struct DecodedMesh {
    std::vector<std::array<float, 2>> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;
};
// Checks the decoded counts against the expected ones and every index against the
// vertex count.
Result<DecodedMesh> dracoDecode(std::span<const std::byte> stored, uint32_t vertexCount,
                                uint32_t triangleCount);

template <class T>
std::span<const std::byte> asBytes(const std::vector<T>& values) {
    return std::as_bytes(std::span<const T>(values));
}

}  // namespace tessera::format::detail
