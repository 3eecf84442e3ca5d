#version 450
// Blends the layers per pixel, a full-screen triangle into the output: a soft depth test
// keeps the fragments within a relative tolerance of the nearest one, ULR weights
// (ibr/BlendWeights.h: the same ranks and weights) mix them. Alpha 1 where covered, 0 at
// holes; fill_pull_output.comp counts the holes, flags their tiles and pulls the first
// pull-push level from the output. A fragment shader, not a compute one: on lavapipe a
// full-screen draw costs about half a compute dispatch over the same pixels
// (bench_device_floor). The layers are storage images: an imageLoad costs about a sixth of a
// texelFetch through a sampler there.
#extension GL_GOOGLE_include_directive : require
#include "SharedTypes.h"

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1, rgba8) uniform readonly image2D layerColour[kMaxLayers];
layout(set = 0, binding = 2, r32f) uniform readonly image2D layerDepth[kMaxLayers];
layout(location = 0) out vec4 outColour;

const vec3 kTint[4] = vec3[4](vec3(0.45, 0.0, 0.0), vec3(0.85, 0.25, 0.25), vec3(0.1, 0.3, 0.95),
                              vec3(0.15, 0.7, 0.3));

// ibr::blendPenalty: the angle between the rays from `point` to the input and the novel
// centre, plus resolutionWeight * max(0, di - dn) / di, written as 1 - dn / di with one
// inverse square root (dn and 1 / dn are the pixel's, shared by the layers).
float blendPenalty(vec3 point, vec3 inputCentre, vec3 toNovel, float dn, float invDn,
                   float resolutionWeight) {
    vec3 toInput = inputCentre - point;
    float di2 = dot(toInput, toInput);
    if (!(di2 > 0.0)) return 0.0;
    float invDi = inversesqrt(di2);
    float angle = dn > 0.0 ? acos(clamp(dot(toInput, toNovel) * invDi * invDn, -1.0, 1.0)) : 0.0;
    return angle + resolutionWeight * max(0.0, 1.0 - dn * invDi);
}

// 1 where candidate j (penalty pj) ranks before each candidate in (penalty, index) order.
vec4 before(float pj, int j, vec4 pen) {
    vec4 tie = vec4(equal(vec4(pj), pen)) * vec4(greaterThan(ivec4(0, 1, 2, 3), ivec4(j)));
    return min(vec4(lessThan(vec4(pj), pen)) + tie, vec4(1.0));
}

// The blended colour of pixel p, alpha 1; alpha 0 where no layer covers it.
vec4 blendPixel(ivec2 p) {
    int count = int(frame.viewport.w);
    vec4 colour[kMaxLayers];
    float depth[kMaxLayers];
    float nearest = 1e30;
    // Constant descriptor indices: a loop index into the image arrays makes lavapipe take
    // its generic (dynamically indexed) path, several times slower per load.
    colour[0] = count > 0 ? imageLoad(layerColour[0], p) : vec4(0.0);
    colour[1] = count > 1 ? imageLoad(layerColour[1], p) : vec4(0.0);
    colour[2] = count > 2 ? imageLoad(layerColour[2], p) : vec4(0.0);
    colour[3] = count > 3 ? imageLoad(layerColour[3], p) : vec4(0.0);
    depth[0] = colour[0].a > 0.0 ? imageLoad(layerDepth[0], p).r : 1e30;
    depth[1] = colour[1].a > 0.0 ? imageLoad(layerDepth[1], p).r : 1e30;
    depth[2] = colour[2].a > 0.0 ? imageLoad(layerDepth[2], p).r : 1e30;
    depth[3] = colour[3].a > 0.0 ? imageLoad(layerDepth[3], p).r : 1e30;
    for (int i = 0; i < kMaxLayers; ++i) nearest = min(nearest, depth[i]);
    if (nearest >= 1e30) return vec4(0.0);
    vec3 pix = vec3(vec2(p) + 0.5, 1.0);
    vec3 ray = vec3(dot(frame.novelRay0.xyz, pix), dot(frame.novelRay1.xyz, pix),
                    dot(frame.novelRay2.xyz, pix));
    vec3 point = frame.novelCentre.xyz + nearest * ray;
    float limit = nearest * (1.0 + frame.blend.x);
    // Candidates pass the soft depth test; the others get an infinite penalty. Written as
    // vector selects, not branches and indexed loops: on lavapipe that halves the blend.
    const float kNone = 1e30;
    bvec4 valid = bvec4(colour[0].a > 0.0 && depth[0] <= limit, colour[1].a > 0.0 && depth[1] <= limit,
                        colour[2].a > 0.0 && depth[2] <= limit, colour[3].a > 0.0 && depth[3] <= limit);
    vec3 toNovel = frame.novelCentre.xyz - point;
    float dn = length(toNovel);
    float invDn = dn > 0.0 ? 1.0 / dn : 0.0;
    float rw = frame.blend.y;
    vec4 pen = vec4(blendPenalty(point, frame.layers[0].centre.xyz, toNovel, dn, invDn, rw),
                    blendPenalty(point, frame.layers[1].centre.xyz, toNovel, dn, invDn, rw),
                    blendPenalty(point, frame.layers[2].centre.xyz, toNovel, dn, invDn, rw),
                    blendPenalty(point, frame.layers[3].centre.xyz, toNovel, dn, invDn, rw));
    pen = mix(vec4(kNone), pen, valid);
    vec4 validF = vec4(valid);
    int n = int(dot(validF, vec4(1.0)));
    // blendWeights(pen, n, k) without sorting: a candidate's rank is the number of
    // candidates before it in (penalty, index) order, the same order as the C++ sort.
    int k = clamp(int(frame.blend.z), 1, n);
    const ivec4 index = ivec4(0, 1, 2, 3);
    ivec4 rank = ivec4(0);
    rank += ivec4(before(pen.x, 0, pen)) * int(valid.x);
    rank += ivec4(before(pen.y, 1, pen)) * int(valid.y);
    rank += ivec4(before(pen.z, 2, pen)) * int(valid.z);
    rank += ivec4(before(pen.w, 3, pen)) * int(valid.w);
    rank = mix(ivec4(kMaxLayers), rank, valid);
    vec4 penValid = pen * validF;  // 0 for the others
    float worst = max(max(penValid.x, penValid.y), max(penValid.z, penValid.w));
    vec4 atK = vec4(equal(rank, ivec4(k)));
    float thresh = k < n ? dot(atK, penValid) : worst + 1e-3;
    float best = dot(vec4(equal(rank, ivec4(0))), penValid);
    vec4 chosen = vec4(lessThan(rank, ivec4(k)));
    vec4 w = thresh > 0.0 ? chosen * max(vec4(0.0), 1.0 - penValid / thresh) : vec4(0.0);
    float sum = w.x + w.y + w.z + w.w;
    if (!(sum > 0.0)) {
        w = chosen * vec4(equal(pen, vec4(best)));
        sum = w.x + w.y + w.z + w.w;
    }
    w /= sum;
    vec3 rgb = w.x * colour[0].rgb + w.y * colour[1].rgb + w.z * colour[2].rgb +
               w.w * colour[3].rgb;
    int bestLayer = rank.y == 0 ? 1 : rank.z == 0 ? 2 : rank.w == 0 ? 3 : 0;
    if (frame.blend.w > 0.5) {
        int label = clamp(int(colour[bestLayer].a * 4.0 + 0.5) - 1, 0, 3);
        rgb = mix(rgb, kTint[label], 0.6);
    }
    return vec4(rgb, 1.0);
}

void main() {
    outColour = blendPixel(ivec2(gl_FragCoord.xy));
}
