#version 450
// Pull-push, pull: a level from the 2x2 texels of the finer level below it (the last row and
// column repeated at an odd size).
#extension GL_GOOGLE_include_directive : require
#include "PullPush.glsl"

layout(set = 0, binding = 0, rgba16f) uniform readonly image2D fine;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D coarse;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(coarse)))) return;
    ivec2 last = imageSize(fine) - 1;
    vec4 sum = imageLoad(fine, min(2 * p, last)) + imageLoad(fine, min(2 * p + ivec2(1, 0), last)) +
               imageLoad(fine, min(2 * p + ivec2(0, 1), last)) + imageLoad(fine, min(2 * p + 1, last));
    imageStore(coarse, p, pulled(sum));
}
