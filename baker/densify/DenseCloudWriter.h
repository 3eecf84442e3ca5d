#pragma once
// Writes fused points as the baker reads them (pipeline/DensePoints.h): a binary
// little-endian PLY (x, y, z float; red, green, blue uchar) and `<ply>.vis` beside it.

#include <filesystem>
#include <vector>

#include "densify/Fusion.h"
#include "tessera/core/Result.h"

namespace tessera::densify {

// Both files are written atomically, the visibility first: an interrupted run never leaves a
// PLY whose visibility file belongs to another cloud without the reader noticing (counts).
// A file whose bytes would not change is left untouched (its modification time too).
Status writeDenseCloud(const std::filesystem::path& ply, const std::vector<FusedPoint>& points);

}  // namespace tessera::densify
