#version 450
// Writes the interpolated texture coordinate as colour: a fragment shader whose output a
// test can predict per pixel (red = u, green = v, blue and alpha from push constants).
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColour;
layout(push_constant) uniform Push { vec2 blueAlpha; } push;

void main() {
    outColour = vec4(inUv, push.blueAlpha);
}
