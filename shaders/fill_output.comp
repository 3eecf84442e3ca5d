#version 450
// Pull-push, last step: the output's holes (alpha 0) from the filled half-size level;
// covered pixels keep the blend's colour.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform image2D outputImage;
#define PULL_PUSH_COARSE coarse  // upsampled() reads it
#include "PullPush.glsl"

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(outputImage)))) return;
    if (imageLoad(outputImage, p).a > 0.0) return;
    vec4 c = upsampled(p);
    imageStore(outputImage, p, c.a > 0.0 ? clamp(vec4(c.rgb / c.a, 1.0), 0.0, 1.0) : vec4(0.0));
}
