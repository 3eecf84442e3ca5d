// Included by blend.frag (BLEND_LAYERS 8) and blend4.frag (BLEND_LAYERS 4): the blend for
// frames of up to BLEND_LAYERS layers. With 4, layers 4-7 (the "b" half of every vector) are
// known empty when the shader is compiled, so their loads, penalties and ranks are not in it:
// the frames of the default 4 layers do not pay for the 8 the renderer can draw.
//
// Blends the layers per pixel (up to kMaxLayers, the frame's views), a full-screen triangle
// into the output: a soft depth test keeps the fragments within a relative tolerance behind
// the surface (the nearest fragment another layer agrees with), ULR weights
// (ibr/BlendWeights.h: the same surface, ranks and weights) mix the best k of them. Alpha 0
// at holes, else the pixel's opacity (1, or from its blended confidences and how much the
// blended views agree: ibr::blendOpacity, ibr::blendAgreement); fill_pull_output.comp counts
// the holes, flags the tiles holding a hole or a translucent pixel and pulls the first
// pull-push level from the output. A fragment shader, not a compute one: on lavapipe a
// full-screen draw is cheaper than a compute dispatch over the same pixels
// (bench_device_floor measures both). The layers are storage images: an imageLoad is cheaper
// than a texelFetch through a sampler there.
#include "SharedTypes.h"

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
// Each layer's view in its own camera, coarse (renderer ViewDepthImage.h): per block the
// nearest depth it draws there, -1 where it draws nothing with depth.
#ifdef TESSERA_WEB
// WebGL2 has no storage images: the layers are layers of two texture arrays, the view depth
// images textures of their own sizes, all read texel by texel.
layout(set = 0, binding = 1) uniform sampler2DArray layerColour;
layout(set = 0, binding = 2) uniform sampler2DArray layerDepth;
layout(set = 0, binding = 3) uniform sampler2D viewDepth[kMaxLayers];
#define LOAD_LAYER_COLOUR(i, p) texelFetch(layerColour, ivec3(p, i), 0)
#define LOAD_LAYER_DEPTH(i, p) texelFetch(layerDepth, ivec3(p, i), 0)
#define LOAD_VIEW_DEPTH(i, p) texelFetch(viewDepth[i], p, 0)
#define VIEW_DEPTH_SIZE(i) textureSize(viewDepth[i], 0)
#else
layout(set = 0, binding = 1, rgba8) uniform readonly image2D layerColour[kMaxLayers];
layout(set = 0, binding = 2, r32f) uniform readonly image2D layerDepth[kMaxLayers];
layout(set = 0, binding = 3, r32f) uniform readonly image2D viewDepth[kMaxLayers];
#define LOAD_LAYER_COLOUR(i, p) imageLoad(layerColour[i], p)
#define LOAD_LAYER_DEPTH(i, p) imageLoad(layerDepth[i], p)
#define LOAD_VIEW_DEPTH(i, p) imageLoad(viewDepth[i], p)
#define VIEW_DEPTH_SIZE(i) imageSize(viewDepth[i])
#endif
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

// 1 where candidate j (penalty pj) ranks before each of the four candidates `index` (penalties
// pen) in (penalty, index) order.
vec4 before(float pj, int j, vec4 pen, ivec4 index) {
    vec4 tie = vec4(equal(vec4(pj), pen)) * vec4(greaterThan(index, ivec4(j)));
    return min(vec4(lessThan(vec4(pj), pen)) + tie, vec4(1.0));
}

float sum4(vec4 v) { return v.x + v.y + v.z + v.w; }

// A fragment's blend confidence (1..kFullConfidence) from its layer alpha, which holds it over
// the fragment's label code.
float fragmentConfidence(float alpha) {
    return floor(alpha * (255.0 / 4.0) + 0.01) * (1.0 / float(kFullConfidence));
}
vec4 fragmentConfidence(vec4 alpha) {
    return floor(alpha * (255.0 / 4.0) + 0.01) * (1.0 / float(kFullConfidence));
}

// Pixel p of every layer: its colour (0 past the frame's layers) and depth (1e30 where the
// layer does not cover it). Constant descriptor indices: a loop index into the image arrays
// makes lavapipe take its generic (dynamically indexed) path, several times slower per load.
void loadLayers(ivec2 p, int count, out vec4 colour[kMaxLayers], out float depth[kMaxLayers]) {
    colour[0] = count > 0 ? LOAD_LAYER_COLOUR(0, p) : vec4(0.0);
    colour[1] = count > 1 ? LOAD_LAYER_COLOUR(1, p) : vec4(0.0);
    colour[2] = count > 2 ? LOAD_LAYER_COLOUR(2, p) : vec4(0.0);
    colour[3] = count > 3 ? LOAD_LAYER_COLOUR(3, p) : vec4(0.0);
    depth[0] = colour[0].a > 0.0 ? LOAD_LAYER_DEPTH(0, p).r : 1e30;
    depth[1] = colour[1].a > 0.0 ? LOAD_LAYER_DEPTH(1, p).r : 1e30;
    depth[2] = colour[2].a > 0.0 ? LOAD_LAYER_DEPTH(2, p).r : 1e30;
    depth[3] = colour[3].a > 0.0 ? LOAD_LAYER_DEPTH(3, p).r : 1e30;
#if BLEND_LAYERS > 4
    colour[4] = count > 4 ? LOAD_LAYER_COLOUR(4, p) : vec4(0.0);
    colour[5] = count > 5 ? LOAD_LAYER_COLOUR(5, p) : vec4(0.0);
    colour[6] = count > 6 ? LOAD_LAYER_COLOUR(6, p) : vec4(0.0);
    colour[7] = count > 7 ? LOAD_LAYER_COLOUR(7, p) : vec4(0.0);
    depth[4] = colour[4].a > 0.0 ? LOAD_LAYER_DEPTH(4, p).r : 1e30;
    depth[5] = colour[5].a > 0.0 ? LOAD_LAYER_DEPTH(5, p).r : 1e30;
    depth[6] = colour[6].a > 0.0 ? LOAD_LAYER_DEPTH(6, p).r : 1e30;
    depth[7] = colour[7].a > 0.0 ? LOAD_LAYER_DEPTH(7, p).r : 1e30;
#else
    for (int i = 4; i < kMaxLayers; ++i) {
        colour[i] = vec4(0.0);
        depth[i] = 1e30;
    }
#endif
}

// ibr::blendSurfaceDepth: the nearest fragment that another layer agrees with (within the
// tolerance), so that one view's misplaced fragment in front does not hide the surface the
// others draw; where no two layers agree, the nearest. agreed[i]: another layer agrees with
// layer i (the visibility test reuses it).
float agreedSurfaceDepth(float depth[kMaxLayers], vec4 depthA, vec4 depthB, float nearest,
                         float tol, out bool agreed[kMaxLayers]) {
    float surface = 1e30;
    for (int i = 0; i < BLEND_LAYERS; ++i) {
        float d = depth[i];
        vec4 agreeA = vec4(lessThanEqual(abs(depthA - d), tol * min(depthA, vec4(d))));
        vec4 agreeB = vec4(lessThanEqual(abs(depthB - d), tol * min(depthB, vec4(d))));
        agreed[i] = d < 1e30 && sum4(agreeA) + sum4(agreeB) >= 2.0;
        if (agreed[i]) surface = min(surface, d);
    }
    if (surface >= 1e30) surface = nearest;
    return surface;
}

// How many of the frame's views other than layer i see past the point X4 (ibr::seesPast): it
// projects into the view and all the view draws at that pixel (viewDepth) lies beyond it.
int seesPastCount(int i, vec4 X4, int count, float tol) {
    int past = 0;
    // Constant descriptor indices (see loadLayers).
#define SEES_PAST(J)                                                                               \
    if ((J) != i && (J) < count) {                                                                 \
        float z = dot(frame.layers[J].proj2, X4);                                                  \
        vec2 uv = vec2(dot(frame.layers[J].proj0, X4), dot(frame.layers[J].proj1, X4)) / z;        \
        if (z > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) &&                                     \
            all(lessThan(uv, frame.layers[J].size.xy))) {                                          \
            ivec2 sz = VIEW_DEPTH_SIZE(J);                                                         \
            float seen = LOAD_VIEW_DEPTH(J,                                                        \
                                    min(ivec2(uv * vec2(sz) * frame.layers[J].size.zw), sz - 1)).x;\
            if (seen >= 0.0 && seen > z * (1.0 + tol)) ++past;                                     \
        }                                                                                          \
    }
    SEES_PAST(0)
    SEES_PAST(1)
    SEES_PAST(2)
    SEES_PAST(3)
#if BLEND_LAYERS > 4
    SEES_PAST(4)
    SEES_PAST(5)
    SEES_PAST(6)
    SEES_PAST(7)
#endif
#undef SEES_PAST
    return past;
}

// ibr::blendVisibleSurfaceDepth, the visibility test: where the layers disagree (a fragment
// in front of the surface or beyond its tolerance), a fragment that kRefutingViews of the
// frame's other views see past (ibr::seesPast: all they draw at its pixel lies farther,
// viewDepth; in frames of more layers, half the other views: ibr::refutingViews) is empty
// space, unless its superpixel's confidence is at least ibr::kRefutableConfidence
// (ibr::refutedFragment). The surface is then the nearest agreed fragment not refuted, else
// the nearest not refuted. Only there: elsewhere it is what agreedSurfaceDepth gives, and the
// test's projections are not run.
float visibleSurfaceDepth(float surface, vec4 colour[kMaxLayers], float depth[kMaxLayers],
                          bool agreed[kMaxLayers], vec3 ray, int count, float tol) {
    float lim = surface * (1.0 + tol);
    bool conflict = false;
    for (int i = 0; i < BLEND_LAYERS; ++i)
        conflict = conflict || depth[i] < surface || (depth[i] > lim && depth[i] < 1e30);
    if (!conflict) return surface;
    int refuting = max(kRefutingViews, (count - 1) / 2);  // ibr::refutingViews
    float agreedFront = 1e30, lone = 1e30;
    for (int i = 0; i < BLEND_LAYERS; ++i) {
        float d = depth[i];
        if (!(d < 1e30)) continue;
        vec4 X4 = vec4(frame.novelCentre.xyz + d * ray, 1.0);
        int past = seesPastCount(i, X4, count, tol);
        float confidence = fragmentConfidence(colour[i].a);
        if (past >= refuting && confidence < frame.visibility.y) continue;
        if (agreed[i])
            agreedFront = min(agreedFront, d);
        else
            lone = min(lone, d);
    }
    if (agreedFront < 1e30)
        surface = agreedFront;
    else if (lone < 1e30)
        surface = lone;
    return surface;
}

// Candidates pass the soft depth test (from the surface to its tolerance behind it); the
// others get an infinite penalty. Written as vector selects, not branches and indexed loops:
// on lavapipe that halves the blend.
const float kNone = 1e30;

// Each layer's ULR penalty at the surface point (kNone for the layers that are not
// candidates) and whether it is a candidate.
void candidatePenalties(float surface, float tol, vec3 ray, vec4 depthA, vec4 depthB,
                        out vec4 penA, out vec4 penB, out bvec4 validA, out bvec4 validB) {
    vec3 point = frame.novelCentre.xyz + surface * ray;
    float limit = surface * (1.0 + tol);
    // Uncovered layers hold depth 1e30; fragments in front of the surface are outliers.
    validA = bvec4(vec4(lessThanEqual(depthA, vec4(limit))) *
                   vec4(greaterThanEqual(depthA, vec4(surface))));
#if BLEND_LAYERS > 4
    validB = bvec4(vec4(lessThanEqual(depthB, vec4(limit))) *
                   vec4(greaterThanEqual(depthB, vec4(surface))));
#else
    validB = bvec4(false);
#endif
    vec3 toNovel = frame.novelCentre.xyz - point;
    float dn = length(toNovel);
    float invDn = dn > 0.0 ? 1.0 / dn : 0.0;
    float rw = frame.blend.y;
    penA = vec4(blendPenalty(point, frame.layers[0].centre.xyz, toNovel, dn, invDn, rw),
                blendPenalty(point, frame.layers[1].centre.xyz, toNovel, dn, invDn, rw),
                blendPenalty(point, frame.layers[2].centre.xyz, toNovel, dn, invDn, rw),
                blendPenalty(point, frame.layers[3].centre.xyz, toNovel, dn, invDn, rw));
#if BLEND_LAYERS > 4
    penB = vec4(blendPenalty(point, frame.layers[4].centre.xyz, toNovel, dn, invDn, rw),
                blendPenalty(point, frame.layers[5].centre.xyz, toNovel, dn, invDn, rw),
                blendPenalty(point, frame.layers[6].centre.xyz, toNovel, dn, invDn, rw),
                blendPenalty(point, frame.layers[7].centre.xyz, toNovel, dn, invDn, rw));
#else
    penB = vec4(kNone);
#endif
    penA = mix(vec4(kNone), penA, validA);
    penB = mix(vec4(kNone), penB, validB);
}

// blendWeights(pen, n, k) without sorting: a candidate's rank is the number of candidates
// before it in (penalty, index) order, the same order as the C++ sort; kMaxLayers for the
// layers that are not candidates.
void candidateRanks(vec4 penA, vec4 penB, bvec4 validA, bvec4 validB, out ivec4 rankA,
                    out ivec4 rankB) {
    vec4 validFA = vec4(validA), validFB = vec4(validB);
    const ivec4 indexA = ivec4(0, 1, 2, 3), indexB = ivec4(4, 5, 6, 7);
    vec4 rankFA = vec4(0.0), rankFB = vec4(0.0);
    for (int j = 0; j < 4; ++j) {
        rankFA += before(penA[j], j, penA, indexA) * validFA[j];
#if BLEND_LAYERS > 4
        rankFB += before(penA[j], j, penB, indexB) * validFA[j];
        rankFA += before(penB[j], j + 4, penA, indexA) * validFB[j];
        rankFB += before(penB[j], j + 4, penB, indexB) * validFB[j];
#endif
    }
    rankA = mix(ivec4(kMaxLayers), ivec4(rankFA + 0.5), validA);
    rankB = mix(ivec4(kMaxLayers), ivec4(rankFB + 0.5), validB);
}

// The penalty of the candidate of rank `rank` (0 where there is none); penValid holds the
// candidates' penalties, 0 for the others.
float penaltyOfRank(int rank, ivec4 rankA, ivec4 rankB, vec4 penValidA, vec4 penValidB) {
    return dot(vec4(equal(rankA, ivec4(rank))), penValidA) +
           dot(vec4(equal(rankB, ivec4(rank))), penValidB);
}

// The ULR weights of the k chosen candidates, normalised: each falls to 0 at thresh (the
// penalty of the first candidate not chosen) and is scaled by its confidence.
void ulrWeights(float thresh, float best, vec4 chosenA, vec4 chosenB, vec4 confA, vec4 confB,
                vec4 penA, vec4 penB, vec4 penValidA, vec4 penValidB, out vec4 wA, out vec4 wB) {
    // ibr::epipoleFactor: near its own camera a view's weight grows as 1 / P, so that at an
    // input camera the blend is that view's photo.
    float eps = frame.epipole.x;
    vec4 nearA = 1.0 + eps / max(penValidA, vec4(1e-6));
    vec4 nearB = 1.0 + eps / max(penValidB, vec4(1e-6));
    wA = thresh > 0.0 ? chosenA * confA * max(vec4(0.0), 1.0 - penValidA / thresh) * nearA
                     : vec4(0.0);
    wB = thresh > 0.0 ? chosenB * confB * max(vec4(0.0), 1.0 - penValidB / thresh) * nearB
                     : vec4(0.0);
    float sum = sum4(wA) + sum4(wB);
    // Where every chosen weight is 0, the best candidates (ties included) share the pixel.
    if (!(sum > 0.0)) {
        wA = chosenA * vec4(equal(penA, vec4(best)));
        wB = chosenB * vec4(equal(penB, vec4(best)));
        sum = sum4(wA) + sum4(wB);
    }
    wA /= sum;
    wB /= sum;
}

// ibr::blendOpacity: from the confidences of the views that blend here, faded in with their
// penalty; the hole fill (fill_output.comp) takes the rest. Never 0, which marks a hole.
float confidenceOpacity(vec4 wA, vec4 wB, vec4 confA, vec4 confB, vec4 penValidA, vec4 penValidB) {
    vec4 fadeA = min(vec4(1.0), penValidA / frame.confidence.z);
    vec4 fadeB = min(vec4(1.0), penValidB / frame.confidence.z);
    vec4 oA = vec4(greaterThan(wA, vec4(0.0))) * (1.0 - (1.0 - confA) * fadeA);
    vec4 oB = vec4(greaterThan(wB, vec4(0.0))) * (1.0 - (1.0 - confB) * fadeB);
    vec4 o = max(oA, oB);
    return clamp(max(max(o.x, o.y), max(o.z, o.w)), 1.0 / 255.0, 1.0);
}

// ibr::blendAgreement: where the blended views disagree on the colour, the fill (a local
// average) takes the pixel in proportion, as ULR's wider blend would smooth it. The colours
// are compared with each view's exposure divided out (1 where that is off; the layers past
// the frame's hold 0 and weigh 0).
float agreementOpacity(float opacity, vec4 colour[kMaxLayers], vec4 wA, vec4 wB) {
    vec3 even[kMaxLayers];
    vec3 mean = vec3(0.0);
    for (int i = 0; i < kMaxLayers; ++i)
        even[i] = colour[i].rgb / max(frame.layers[i].exposure.rgb, vec3(1e-3));
    for (int i = 0; i < 4; ++i) mean += wA[i] * even[i] + wB[i] * even[i + 4];
    float spread = 0.0;
    for (int i = 0; i < 4; ++i) {
        vec3 a = even[i] - mean, b = even[i + 4] - mean;
        spread += wA[i] * dot(a, a) + wB[i] * dot(b, b);
    }
    return clamp(opacity * exp(-spread / (3.0 * frame.confidence.w)), 1.0 / 255.0, 1.0);
}

// The pixel's opacity: 1, or from its blended confidences, how much the blended views agree
// and whether only one view draws it; always 1 under the label tint, which shows every label.
float pixelOpacity(vec4 colour[kMaxLayers], vec4 wA, vec4 wB, vec4 confA, vec4 confB,
                   vec4 penValidA, vec4 penValidB, int n, float best) {
    float opacity = 1.0;
    if (frame.confidence.y > 0.5 && frame.blend.w < 0.5)
        opacity = confidenceOpacity(wA, wB, confA, confB, penValidA, penValidB);
    if (frame.confidence.w > 0.0 && frame.blend.w < 0.5)
        opacity = agreementOpacity(opacity, colour, wA, wB);
    // ibr::loneViewOpacity: a surface only one view draws here, unconfirmed, shows the fill
    // through in proportion (not at that view's own camera).
    if (n == 1 && frame.lone.x < 1.0 && frame.blend.w < 0.5) {
        float fade = min(1.0, best / frame.confidence.z);
        opacity = clamp(opacity * (1.0 - (1.0 - frame.lone.x) * fade), 1.0 / 255.0, 1.0);
    }
    return opacity;
}

// The blended colour of pixel p, alpha its opacity; alpha 0 where no layer covers it. Layers
// 0-3 are the "a" half of each vector, 4-7 the "b" half.
vec4 blendPixel(ivec2 p) {
    int count = int(frame.viewport.w);
    vec4 colour[kMaxLayers];
    float depth[kMaxLayers];
    loadLayers(p, count, colour, depth);
    vec4 depthA = vec4(depth[0], depth[1], depth[2], depth[3]);
    vec4 depthB = vec4(depth[4], depth[5], depth[6], depth[7]);
    vec4 m = min(depthA, depthB);
    float nearest = min(min(m.x, m.y), min(m.z, m.w));
    if (nearest >= 1e30) return vec4(0.0);
    float tol = frame.blend.x;
    bool agreed[kMaxLayers];
    float surface = agreedSurfaceDepth(depth, depthA, depthB, nearest, tol, agreed);
    vec3 pix = vec3(vec2(p) + 0.5, 1.0);
    vec3 ray = vec3(dot(frame.novelRay0.xyz, pix), dot(frame.novelRay1.xyz, pix),
                    dot(frame.novelRay2.xyz, pix));
    if (frame.visibility.x > 0.5)
        surface = visibleSurfaceDepth(surface, colour, depth, agreed, ray, count, tol);
    vec4 penA, penB;
    bvec4 validA, validB;
    candidatePenalties(surface, tol, ray, depthA, depthB, penA, penB, validA, validB);
    vec4 validFA = vec4(validA), validFB = vec4(validB);
    int n = int(sum4(validFA) + sum4(validFB));
    int k = clamp(int(frame.blend.z), 1, n);
    ivec4 rankA, rankB;
    candidateRanks(penA, penB, validA, validB, rankA, rankB);
    vec4 penValidA = penA * validFA, penValidB = penB * validFB;  // 0 for the others
    vec4 mx = max(penValidA, penValidB);
    float worst = max(max(mx.x, mx.y), max(mx.z, mx.w));
    float thresh = k < n ? penaltyOfRank(k, rankA, rankB, penValidA, penValidB) : worst + 1e-3;
    float best = penaltyOfRank(0, rankA, rankB, penValidA, penValidB);
    vec4 chosenA = vec4(lessThan(rankA, ivec4(k))), chosenB = vec4(lessThan(rankB, ivec4(k)));
    vec4 alphaA = vec4(colour[0].a, colour[1].a, colour[2].a, colour[3].a);
    vec4 alphaB = vec4(colour[4].a, colour[5].a, colour[6].a, colour[7].a);
    vec4 confA = vec4(1.0), confB = vec4(1.0);
    if (frame.confidence.x > 0.5) {
        confA = fragmentConfidence(alphaA);
        confB = fragmentConfidence(alphaB);
    }
    vec4 wA, wB;
    ulrWeights(thresh, best, chosenA, chosenB, confA, confB, penA, penB, penValidA, penValidB, wA,
               wB);
    vec3 rgb = wA.x * colour[0].rgb + wA.y * colour[1].rgb + wA.z * colour[2].rgb +
               wA.w * colour[3].rgb + wB.x * colour[4].rgb + wB.y * colour[5].rgb +
               wB.z * colour[6].rgb + wB.w * colour[7].rgb;
    float opacity = pixelOpacity(colour, wA, wB, confA, confB, penValidA, penValidB, n, best);
    if (frame.blend.w > 0.5) {
        // The label of the best candidate (rank 0).
        vec4 isBestA = vec4(equal(rankA, ivec4(0))), isBestB = vec4(equal(rankB, ivec4(0)));
        float alpha = dot(isBestA, alphaA) + dot(isBestB, alphaB);
        int label = int(alpha * 255.0 + 0.5) & 3;
        rgb = mix(rgb, kTint[label], 0.6);
    }
    return vec4(rgb, opacity);
}
