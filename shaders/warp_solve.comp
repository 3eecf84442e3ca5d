#version 450
// The per-frame SWARP work of one view on the device, one invocation per warped superpixel
// (engine/renderer/src/WarpSolve.cpp is the CPU reference, and this follows it step by step):
// project the samples into the novel camera (a sample behind it: the superpixel is not
// drawn), their median depth, the solve as one mat-vec with the operator precomputed at
// load, the plausibility check against the fronto-parallel mesh (ibr::plausibleWarp: a
// flipped triangle or an area ratio beyond the bound draws that mesh instead), and the
// triangle list for warp.vert. A superpixel that is not drawn writes degenerate triangles
// (w = 0: clipped), so every superpixel's vertex range is fixed at load.
// No shared memory and no barriers: on lavapipe a barrier turns a shader into coroutines, and
// a workgroup per superpixel (64 invocations, 5 barriers) costs many times this shader's
// frame time in swarp mode; on a GPU the work per superpixel is small either way.
#extension GL_GOOGLE_include_directive : require
#include "SharedTypes.h"

layout(local_size_x = kWarpSolveGroup) in;

layout(std430, set = 0, binding = 0) readonly buffer Headers { WarpHeader headers[]; };
layout(std430, set = 0, binding = 1) readonly buffer Samples { WarpSampleRecord samples[]; };
layout(std430, set = 0, binding = 2) readonly buffer Vertices { WarpVertexRecord vertices[]; };
layout(std430, set = 0, binding = 3) readonly buffer Triangles { uvec4 triangles[]; };
layout(std430, set = 0, binding = 4) readonly buffer Operator { float weights[]; };
layout(std430, set = 0, binding = 5) readonly buffer Draws { uvec4 draws[]; };
// Per sample: p - s (xy), camera depth (z, and w: permuted by the median's selection). Per
// vertex: solved xy, fronto-parallel xy.
layout(std430, set = 0, binding = 6) buffer SampleScratch { vec4 sampleScratch[]; };
layout(std430, set = 0, binding = 7) buffer VertexScratch { float vertexScratch[]; };
struct OutVertex {
    vec2 novel;
    vec2 source;
    float depth;
    uint id;
};
layout(std430, set = 0, binding = 8) writeonly buffer Out { OutVertex outVertices[]; };
layout(push_constant) uniform Push { WarpSolvePush pc; };

vec3 toNovel(vec3 x) {
    return vec3(dot(pc.row0.xyz, x) + pc.row0.w, dot(pc.row1.xyz, x) + pc.row1.w,
                dot(pc.row2.xyz, x) + pc.row2.w);
}
vec2 pixelOf(vec3 c) {
    return vec2(pc.intrinsics.x * c.x / c.z + pc.intrinsics.z,
                pc.intrinsics.y * c.y / c.z + pc.intrinsics.w);
}
float signedArea(vec2 a, vec2 b, vec2 c) {
    return 0.5 * ((b - a).x * (c - a).y - (b - a).y * (c - a).x);
}
vec2 solvedAt(uint v) { return vec2(vertexScratch[4 * v], vertexScratch[4 * v + 1]); }
vec2 frontoAt(uint v) { return vec2(vertexScratch[4 * v + 2], vertexScratch[4 * v + 3]); }
bool finite(float x) { return !isnan(x) && !isinf(x); }

// The n-th smallest of the w values in sampleScratch[first, first + count) (quickselect: it
// permutes them); afterwards those before it are not larger.
float select(uint first, uint count, uint n) {
    uint lo = first, hi = first + count - 1u, target = first + n;
    while (lo < hi) {
        const float pivot = sampleScratch[(lo + hi) / 2u].w;
        uint i = lo, j = hi;
        while (i <= j) {
            while (sampleScratch[i].w < pivot) ++i;
            while (sampleScratch[j].w > pivot) --j;
            if (i <= j) {
                const float t = sampleScratch[i].w;
                sampleScratch[i].w = sampleScratch[j].w;
                sampleScratch[j].w = t;
                ++i;
                if (j == 0u) break;
                --j;
            }
        }
        if (target <= j) hi = j;
        else if (target >= i) lo = i;
        else break;
    }
    return sampleScratch[target].w;
}

void main() {
    if (gl_GlobalInvocationID.x >= pc.draws.y) return;
    const uvec4 draw = draws[pc.draws.x + gl_GlobalInvocationID.x];
    const WarpHeader h = headers[draw.x];
    const uint s0 = h.samples.x, nk = h.samples.y, v0 = h.samples.z, nv = h.samples.w;
    const uint t0 = h.triangles.x, nt = h.triangles.y, m0 = h.triangles.z;

    // Targets: the samples in the novel image (one behind the camera: not drawn).
    bool drawn = true;
    for (uint k = 0u; k < nk; ++k) {
        const vec3 c = toNovel(samples[s0 + k].point.xyz);
        drawn = drawn && c.z > 1e-6;
        sampleScratch[s0 + k] = vec4(pixelOf(c) - samples[s0 + k].source.xy, c.z, c.z);
    }
    // Median depth (ibr::medianDepth): of rank nk / 2, and the mean with the one before for
    // an even count (the largest of those the selection left before it).
    const uint mid = nk / 2u;
    float depth = select(s0, nk, mid);
    if (nk % 2u == 0u) {
        float below = sampleScratch[s0].w;
        for (uint k = 1u; k < mid; ++k) below = max(below, sampleScratch[s0 + k].w);
        depth = 0.5 * (below + depth);
    }
    // The solve (the operator's blocks [[a, -b], [b, a]] as (a, b), row-major by vertex) and
    // the fronto-parallel mesh (none when a vertex is behind the camera).
    bool fronto = true;
    for (uint v = 0u; v < nv; ++v) {
        vec2 acc = vec2(0.0);
        const uint row = m0 + 2u * v * nk;
        for (uint k = 0u; k < nk; ++k) {
            const vec2 q = sampleScratch[s0 + k].xy;
            const vec2 ab = vec2(weights[row + 2u * k], weights[row + 2u * k + 1u]);
            acc += vec2(ab.x * q.x - ab.y * q.y, ab.y * q.x + ab.x * q.y);
        }
        const vec2 solved = vertices[v0 + v].source.xy + acc;
        const vec3 c = toNovel(vertices[v0 + v].fronto.xyz);
        fronto = fronto && c.z > 1e-9;
        const vec2 f = pixelOf(c);
        const uint o = 4u * (v0 + v);
        vertexScratch[o] = solved.x;
        vertexScratch[o + 1u] = solved.y;
        vertexScratch[o + 2u] = f.x;
        vertexScratch[o + 3u] = f.y;
    }
    // Plausibility (ibr::warpIsPlausible) against the fronto-parallel mesh, where there is one.
    bool useFronto = false;
    for (uint t = 0u; fronto && !useFronto && t < nt; ++t) {
        const uvec3 tri = triangles[t0 + t].xyz + uvec3(v0);
        const float w = signedArea(solvedAt(tri.x), solvedAt(tri.y), solvedAt(tri.z));
        const float f = signedArea(frontoAt(tri.x), frontoAt(tri.y), frontoAt(tri.z));
        const float ratio = abs(w) / abs(f);
        const bool ok = finite(w) && finite(f) && abs(f) > 0.0 && w * f > 0.0 &&
                        !(ratio > pc.bound.x || ratio * pc.bound.x < 1.0);
        useFronto = !ok;
    }
    for (uint v = 0u; v < nv; ++v) {
        const vec2 p = useFronto ? frontoAt(v0 + v) : solvedAt(v0 + v);
        drawn = drawn && finite(p.x) && finite(p.y);
    }

    // The triangle list: the superpixel's depth for every vertex, or nothing.
    for (uint i = 0u; i < 3u * nt; ++i) {
        const uint v = v0 + triangles[t0 + i / 3u][i % 3u];
        OutVertex o;
        o.novel = drawn ? (useFronto ? frontoAt(v) : solvedAt(v)) : vec2(0.0);
        o.source = vertices[v].source.xy;
        o.depth = drawn ? depth : 0.0;
        o.id = h.triangles.w;
        outVertices[draw.y + i] = o;
    }
}
