#version 450
// Pull-push, push: a level's holes (alpha < 1) from the bilinearly sampled coarser level.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 0, rgba16f) uniform image2D fine;
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D coarse;
#define PULL_PUSH_COARSE coarse  // upsampled() reads it
#include "PullPush.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(fine)))) return;
    vec4 c = imageLoad(fine, p);
    if (c.a < 1.0) imageStore(fine, p, c + (1.0 - c.a) * upsampled(p));
}
