#version 450
// Web pull-push, push (fill_push.comp): a level's holes (alpha < 1) from the bilinearly
// sampled coarser level, already pushed. A fragment pass cannot write the texture it reads,
// so the pushed level is a texture of its own.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 0) uniform sampler2D fine;
layout(set = 0, binding = 1) uniform sampler2D coarse;
#define PULL_PUSH_COARSE coarse  // upsampled() reads it
#include "PullPush.glsl"
layout(location = 0) out vec4 outFine;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(fine, p, 0);
    outFine = c.a < 1.0 ? c + (1.0 - c.a) * upsampled(p) : c;
}
