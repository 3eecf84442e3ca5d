#version 450
// A triangle that covers the screen, generated from gl_VertexIndex, with no outputs: for
// fragment shaders that address their pixel by gl_FragCoord (the blend).
void main() {
    vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
