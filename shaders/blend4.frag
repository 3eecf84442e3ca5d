#version 450
// The blend of frames of up to 4 layers: the default frame, whose layers 4-7 are empty; Blend.glsl
// has the shader, this file its layer count.
#extension GL_GOOGLE_include_directive : require
#define BLEND_LAYERS 4
#include "Blend.glsl"

void main() {
    outColour = blendPixel(ivec2(gl_FragCoord.xy));
}
