#version 450
// Web pull-push, last step (fill_output.comp over every pixel, not only the listed tiles:
// a pixel outside them is covered and keeps its colour either way): the output's holes
// (alpha 0) from the filled half-size level, a translucent pixel over the fill by its
// alpha. Written to a target of its own: a fragment pass cannot write the texture it reads.
#extension GL_GOOGLE_include_directive : require
layout(set = 0, binding = 1) uniform sampler2D coarse;
layout(set = 0, binding = 2) uniform sampler2D outputImage;
#define PULL_PUSH_COARSE coarse  // upsampled() reads it
#include "PullPush.glsl"
layout(push_constant) uniform Push { FillPush push; };
layout(location = 0) out vec4 outColour;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 own = texelFetch(outputImage, p, 0);
    outColour = own;
    if (own.a >= 1.0) return;
    if (own.a == 0.0 && push.mode.x == 0u) return;  // an unfilled render keeps its holes
    vec4 c = upsampled(p);
    vec3 fill = c.a > 0.0 ? clamp(c.rgb / c.a, 0.0, 1.0) : vec3(0.0);
    if (own.a > 0.0)
        outColour = vec4(mix(fill, own.rgb, own.a), 1.0);
    else
        outColour = c.a > 0.0 ? vec4(fill, 1.0) : vec4(0.0);
}
