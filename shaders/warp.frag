#version 450
// Texturing of a warped superpixel: the source pixel is interpolated over the mesh.
#extension GL_GOOGLE_include_directive : require
#include "LayerCommon.glsl"
#include "LayerShade.glsl"

layout(location = 0) in vec2 inSource;
layout(location = 1) flat in uint inWord;
layout(location = 2) flat in float inDepth;

void main() {
    shadeLayer(inSource, inWord, inDepth);
}
