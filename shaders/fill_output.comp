#version 450
// Pull-push, last step: the output's holes (alpha 0) from the filled half-size level; a
// translucent pixel (alpha between, Blend.glsl's opacity) over the fill by its alpha; covered
// pixels keep the blend's colour. One workgroup per tile fill_list_tiles.comp listed as
// holding a hole or a translucent pixel (an indirect dispatch): most of the output has none.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform image2D outputImage;
layout(set = 0, binding = 3, std430) readonly buffer HoleTiles { uvec4 header; uint tileWords[]; };
#define PULL_PUSH_COARSE coarse  // upsampled() reads it
#include "PullPush.glsl"
layout(push_constant) uniform Push { FillPush push; };

void main() {
    ivec2 size = imageSize(outputImage);
    ivec2 tiles = (size + kFillTile - 1) / kFillTile;
    uint tile = tileWords[uint(tiles.x * tiles.y) + gl_WorkGroupID.x];
    ivec2 p = ivec2(int(tile) % tiles.x, int(tile) / tiles.x) * kFillTile +
              ivec2(gl_LocalInvocationID.xy);
    if (any(greaterThanEqual(p, size))) return;
    vec4 own = imageLoad(outputImage, p);
    if (own.a >= 1.0) return;
    if (own.a == 0.0 && push.mode.x == 0u) return;  // an unfilled render keeps its holes
    vec4 c = upsampled(p);
    vec3 fill = c.a > 0.0 ? clamp(c.rgb / c.a, 0.0, 1.0) : vec3(0.0);
    if (own.a > 0.0)
        imageStore(outputImage, p, vec4(mix(fill, own.rgb, own.a), 1.0));
    else
        imageStore(outputImage, p, c.a > 0.0 ? vec4(fill, 1.0) : vec4(0.0));
}
