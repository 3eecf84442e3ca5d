#version 450
// Lists the output tiles fill_pull_output.comp flagged as holding a hole (SharedTypes.h kFillTile) and
// counts them into the output fill's indirect dispatch: one invocation per tile.
#extension GL_GOOGLE_include_directive : require
#include "SharedTypes.h"

layout(local_size_x = kFillTile * kFillTile) in;
layout(set = 0, binding = 2, rgba8) uniform readonly image2D outputImage;
layout(set = 0, binding = 3, std430) buffer HoleTiles { uvec4 header; uint tileWords[]; };

void main() {
    ivec2 tiles = (imageSize(outputImage) + kFillTile - 1) / kFillTile;
    uint count = uint(tiles.x * tiles.y);
    uint tile = gl_GlobalInvocationID.x;
    if (tile >= count || tileWords[tile] == 0u) return;
    tileWords[count + atomicAdd(header.x, 1u)] = tile;
}
