#version 450
// Web pull-push, first pull (fill_pull_output.comp without the hole count and the tile
// flags, which only the Vulkan renderer's indirect output fill needs): the half-size level
// from the blend's output, its straight colour premultiplied by its alpha (opacity).
#extension GL_GOOGLE_include_directive : require
#include "PullPush.glsl"

layout(set = 0, binding = 2) uniform sampler2D outputImage;
layout(location = 0) out vec4 outCoarse;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(outputImage, 0) - 1;
    vec4 c00 = texelFetch(outputImage, min(2 * p, last), 0);
    vec4 c10 = texelFetch(outputImage, min(2 * p + ivec2(1, 0), last), 0);
    vec4 c01 = texelFetch(outputImage, min(2 * p + ivec2(0, 1), last), 0);
    vec4 c11 = texelFetch(outputImage, min(2 * p + 1, last), 0);
    c00.rgb *= c00.a;
    c10.rgb *= c10.a;
    c01.rgb *= c01.a;
    c11.rgb *= c11.a;
    outCoarse = pulled(c00 + c10 + c01 + c11);
}
