#version 450
// Pull-push, first pull: the half-size level from the blend's output. The output holds
// straight colour with alpha 0 (hole), 1 (covered) or between (a pixel only inconsistent
// fragments cover, Blend.glsl's opacity): premultiplied here, so that such a pixel counts in
// the fill in proportion. Also counts the output's holes (alpha 0) and flags the 16x16 tiles
// that hold a hole or a translucent pixel (SharedTypes.h kFillTile) for fill_list_tiles.comp;
// it runs even when holes are not filled, for the count.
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
    c00.rgb *= c00.a;
    c10.rgb *= c10.a;
    c01.rgb *= c01.a;
    c11.rgb *= c11.a;
    imageStore(coarse, p, pulled(c00 + c10 + c01 + c11));
    // The 2x2 block's holes; a clamped texel (odd size) is the one already counted.
    bool right = 2 * p.x + 1 < size.x, below = 2 * p.y + 1 < size.y;
    uint holes = uint(c00.a == 0.0) + uint(right && c10.a == 0.0) + uint(below && c01.a == 0.0) +
                 uint(right && below && c11.a == 0.0);
    if (holes != 0u) atomicAdd(header.w, holes);
    if (min(min(c00.a, c10.a), min(c01.a, c11.a)) >= 1.0) return;
    // A plain store: every writer writes 1 (an atomic per hole is costly on lavapipe).
    ivec2 tiles = (size + kFillTile - 1) / kFillTile;
    ivec2 tile = (2 * p) / kFillTile;
    tileWords[tile.y * tiles.x + tile.x] = 1u;
}
