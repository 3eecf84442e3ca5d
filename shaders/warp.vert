#version 450
// SWARP batch: the CPU-solved vertices (novel pixels) with their source pixels.
#extension GL_GOOGLE_include_directive : require
#include "LayerCommon.glsl"

layout(location = 0) in vec2 inNovel;
layout(location = 1) in vec2 inSource;
layout(location = 2) in float inDepth;
layout(location = 3) in uint inWord;
layout(location = 0) out vec2 outSource;
layout(location = 1) flat out uint outWord;
layout(location = 2) flat out float outDepth;

void main() {
    outSource = inSource;
    outWord = inWord;
    outDepth = inDepth;
    gl_Position = clipFromPixelTimesDepth(vec3(inNovel * inDepth, inDepth));
}
