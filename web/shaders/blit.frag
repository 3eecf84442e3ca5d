#version 450
// The page's display: the rendered frame to the canvas. The frame's rows are Vulkan's
// (row 0 at the top) in memory, which GL shows at the bottom: the blit flips them.
layout(set = 0, binding = 0) uniform sampler2D frameImage;
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColour;

void main() {
    outColour = vec4(texture(frameImage, vec2(inUv.x, 1.0 - inUv.y)).rgb, 1.0);
}
