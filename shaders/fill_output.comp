#version 450
// Pull-push, last step: the output's holes (alpha 0) from the filled half-size level;
// covered pixels keep the blend's colour. One workgroup per tile fill_list_tiles.comp listed
// as holding a hole (an indirect dispatch): most of the output has none.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform image2D outputImage;
layout(set = 0, binding = 3, std430) readonly buffer HoleTiles { uvec4 header; uint tileWords[]; };
#define PULL_PUSH_COARSE coarse  // upsampled() reads it
#include "PullPush.glsl"

void main() {
    ivec2 size = imageSize(outputImage);
    ivec2 tiles = (size + kFillTile - 1) / kFillTile;
    uint tile = tileWords[uint(tiles.x * tiles.y) + gl_WorkGroupID.x];
    ivec2 p = ivec2(int(tile) % tiles.x, int(tile) / tiles.x) * kFillTile +
              ivec2(gl_LocalInvocationID.xy);
    if (any(greaterThanEqual(p, size))) return;
    if (imageLoad(outputImage, p).a > 0.0) return;
    vec4 c = upsampled(p);
    imageStore(outputImage, p, c.a > 0.0 ? clamp(vec4(c.rgb / c.a, 1.0), 0.0, 1.0) : vec4(0.0));
}
