#pragma once
// A view's raw plane-sweep depth map on disk: what `densify --shard I/N` writes for each of
// its views and `densify --fuse` reads back, so that fusion on one machine gives exactly the
// points a single-process densify gives (the floats are stored bit for bit).
//
// Layout (little-endian): "TDMP", version (u32), key (u64: what the map was computed from,
// see depthMapKey), width, height (u32), the depth then the score plane (float32, row-major),
// and an xxhash64 of everything before it. Files are written atomically.

#include <cstdint>
#include <filesystem>
#include <string>

#include "densify/DepthMap.h"
#include "tessera/core/Result.h"

namespace tessera::densify {

// Where a view's depth map lives: CAPTURE/dense/depth/view-<visIndex>.tdm (the .vis index is
// fixed by the model, whatever the view's name holds).
std::filesystem::path depthMapPath(const std::filesystem::path& capture, uint32_t visIndex);

Status writeDepthMapFile(const std::filesystem::path& path, uint64_t key, const DepthMap& map);

// Errors name the file: missing, truncated, corrupt (hash), of another capture or options
// (key differs from `expectedKey`), or of another size than expected.
Result<DepthMap> readDepthMapFile(const std::filesystem::path& path, uint64_t expectedKey,
                                  int expectedWidth, int expectedHeight);

}  // namespace tessera::densify
