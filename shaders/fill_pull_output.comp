#version 450
// Pull-push, first pull: the half-size level from the blend's output. The output holds
// straight colour with alpha 0 (hole, colour 0) or 1, so it is premultiplied as it is.
#extension GL_GOOGLE_include_directive : require
#include "PullPush.glsl"

layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform readonly image2D outputImage;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(coarse)))) return;
    ivec2 last = imageSize(outputImage) - 1;
    vec4 sum = imageLoad(outputImage, min(2 * p, last)) +
               imageLoad(outputImage, min(2 * p + ivec2(1, 0), last)) +
               imageLoad(outputImage, min(2 * p + ivec2(0, 1), last)) +
               imageLoad(outputImage, min(2 * p + 1, last));
    imageStore(coarse, p, pulled(sum));
}
