#version 450
// FPLAN / PLAN batch: 6 vertices per quad, pulled from the view's QuadRecord buffer.
#extension GL_GOOGLE_include_directive : require
#include "LayerCommon.glsl"

#ifdef TESSERA_WEB
// WebGL2 has no storage buffers: the QuadRecords are an RGBA32UI texture, 5 texels each
// (corner0..3, ids) in row-major order; the corners are float bits.
layout(set = 1, binding = 2) uniform usampler2D quadTexels;
uvec4 quadTexel(uint i) {
    int width = textureSize(quadTexels, 0).x;
    return texelFetch(quadTexels, ivec2(int(i) % width, int(i) / width), 0);
}
QuadRecord quadAt(uint q) {
    QuadRecord r;
    r.corner0 = uintBitsToFloat(quadTexel(5u * q));
    r.corner1 = uintBitsToFloat(quadTexel(5u * q + 1u));
    r.corner2 = uintBitsToFloat(quadTexel(5u * q + 2u));
    r.corner3 = uintBitsToFloat(quadTexel(5u * q + 3u));
    r.ids = quadTexel(5u * q + 4u);
    return r;
}
#else
layout(set = 1, binding = 2, std430) readonly buffer Quads { QuadRecord quads[]; };
#define quadAt(q) quads[q]
#endif
layout(location = 0) out vec3 outWorld;
layout(location = 1) flat out uint outWord;

const int kCorner[6] = int[6](0, 1, 2, 0, 2, 3);

void main() {
    QuadRecord q = quadAt(push.params.y + uint(gl_VertexIndex / 6));
    int c = kCorner[gl_VertexIndex % 6];
    vec3 x = c == 0 ? q.corner0.xyz : c == 1 ? q.corner1.xyz : c == 2 ? q.corner2.xyz : q.corner3.xyz;
    vec4 w = vec4(x, 1.0);
    vec3 p = vec3(dot(frame.novelProj0, w), dot(frame.novelProj1, w), dot(frame.novelProj2, w));
    outWorld = x;
    outWord = q.ids.x;
    gl_Position = clipFromPixelTimesDepth(p);
}
