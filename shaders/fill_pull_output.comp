#version 450
// Pull-push, first pull: the half-size level from the blend's output. The output holds
// straight colour with alpha 0 (hole, colour 0) or 1, so it is premultiplied as it is. Also
// counts the output's holes and flags the 16x16 tiles that hold one (SharedTypes.h
// kFillTile) for fill_list_tiles.comp; it runs even when holes are not filled, for the count.
#extension GL_GOOGLE_include_directive : require
#include "PullPush.glsl"

layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform readonly image2D outputImage;
layout(set = 0, binding = 3, std430) buffer HoleTiles { uvec4 header; uint tileWords[]; };

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(coarse)))) return;
    ivec2 size = imageSize(outputImage);
    ivec2 last = size - 1;
    vec4 c00 = imageLoad(outputImage, min(2 * p, last));
    vec4 c10 = imageLoad(outputImage, min(2 * p + ivec2(1, 0), last));
    vec4 c01 = imageLoad(outputImage, min(2 * p + ivec2(0, 1), last));
    vec4 c11 = imageLoad(outputImage, min(2 * p + 1, last));
    imageStore(coarse, p, pulled(c00 + c10 + c01 + c11));
    // The 2x2 block's holes; a clamped texel (odd size) is the one already counted.
    bool right = 2 * p.x + 1 < size.x, below = 2 * p.y + 1 < size.y;
    uint holes = uint(c00.a == 0.0) + uint(right && c10.a == 0.0) + uint(below && c01.a == 0.0) +
                 uint(right && below && c11.a == 0.0);
    if (holes == 0u) return;
    atomicAdd(header.w, holes);
    // A plain store: every writer writes 1 (an atomic per hole cost 6 ms at 1280x720).
    ivec2 tiles = (size + kFillTile - 1) / kFillTile;
    ivec2 tile = (2 * p) / kFillTile;
    tileWords[tile.y * tiles.x + tile.x] = 1u;
}
