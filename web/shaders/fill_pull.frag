#version 450
// Web pull-push, pull (fill_pull.comp): a level from the 2x2 texels of the finer level below
// it (the last row and column repeated at an odd size).
#extension GL_GOOGLE_include_directive : require
#include "PullPush.glsl"

layout(set = 0, binding = 0) uniform sampler2D fine;
layout(location = 0) out vec4 outCoarse;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(fine, 0) - 1;
    vec4 sum = texelFetch(fine, min(2 * p, last), 0) +
               texelFetch(fine, min(2 * p + ivec2(1, 0), last), 0) +
               texelFetch(fine, min(2 * p + ivec2(0, 1), last), 0) +
               texelFetch(fine, min(2 * p + 1, last), 0);
    outCoarse = pulled(sum);
}
