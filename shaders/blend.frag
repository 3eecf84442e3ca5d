#version 450
// The blend of frames of up to 8 layers (the renderer draws at most 8); Blend.glsl
// has the shader, this file its layer count.
#extension GL_GOOGLE_include_directive : require
#define BLEND_LAYERS 8
#include "Blend.glsl"

void main() {
    outColour = blendPixel(ivec2(gl_FragCoord.xy));
}
