#version 450
// Fills an image with a constant colour: the smallest shader that exercises the build's
// GLSL -> SPIR-V -> embedded words path, and the runtime's compute dispatch.
layout(local_size_x = 16, local_size_y = 16) in;  // as the renderer's compute passes
layout(set = 0, binding = 0, rgba8) uniform writeonly image2D target;
layout(push_constant) uniform Push { vec4 colour; } push;

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(target)))) return;
    imageStore(target, p, push.colour);
}
