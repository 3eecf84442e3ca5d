#pragma once
// Dense points with visibility: a PLY point cloud (x, y, z; other properties ignored) and
// a COLMAP-style visibility file beside it (`<ply>.vis`: uint64 point count, then per point
// a uint32 count followed by that many uint32 image indices). Indices refer to the model's
// images sorted by image id (COLMAP's dense workspace order).

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::baker {

struct DensePoint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::vector<uint32_t> visibleIn;  // image indices (see above)
};

// Reads ascii or binary_little_endian PLY vertices and the .vis file. Safe for untrusted
// input: counts are checked against the file sizes before allocating.
Result<std::vector<DensePoint>> readDensePoints(const std::filesystem::path& ply);
// The same on the two files' contents already in memory; `plyName` names the PLY in errors
// (the visibility file is named `<plyName>.vis`).
Result<std::vector<DensePoint>> parseDensePoints(std::span<const std::byte> ply,
                                                 std::span<const std::byte> vis,
                                                 std::string_view plyName);

}  // namespace tessera::baker
