#version 450
// Projective texturing of a planar superpixel from its input view, masked by the label map.
#extension GL_GOOGLE_include_directive : require
#include "LayerCommon.glsl"
#include "LayerShade.glsl"

layout(location = 0) in vec3 inWorld;
layout(location = 1) flat in uint inWord;

void main() {
    LayerCamera cam = frame.layers[push.params.x];
    vec4 w = vec4(inWorld, 1.0);
    vec3 s = vec3(dot(cam.proj0, w), dot(cam.proj1, w), dot(cam.proj2, w));
    if (s.z <= 0.0) discard;
    shadeLayer(s.xy / s.z, inWord, dot(frame.novelProj2, w));
}
