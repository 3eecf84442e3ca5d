#version 450
// Blends the layers per pixel: a soft depth test keeps the fragments within a relative
// tolerance of the nearest one, ULR weights (ibr/BlendWeights.h, mirrored line by line)
// mix them. Writes the output (alpha 1 where covered, 0 at holes), counts the holes, and
// writes the first pull-push level (half size) from its tile in shared memory, so the full-size
// premultiplied level is never stored. Storage images, not samplers: on lavapipe an imageLoad
// costs about a sixth of a texelFetch through a sampler.
#extension GL_GOOGLE_include_directive : require
#include "SharedTypes.h"

layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
layout(set = 0, binding = 1, rgba8) uniform readonly image2D layerColour[kMaxLayers];
layout(set = 0, binding = 2, r32f) uniform readonly image2D layerDepth[kMaxLayers];
layout(set = 0, binding = 3, rgba16f) uniform writeonly image2D level1;  // half size
layout(set = 0, binding = 4, std430) buffer Holes { uint holes; };  // pixels nothing covers
layout(set = 0, binding = 5, rgba8) uniform writeonly image2D outputImage;

shared vec4 tile[16][16];  // premultiplied colour, alpha = coverage (0 or 1)
shared uint tileHoles;

const vec3 kTint[3] = vec3[3](vec3(0.45, 0.0, 0.0), vec3(0.85, 0.25, 0.25), vec3(0.1, 0.3, 0.95));

float blendPenalty(vec3 point, vec3 inputCentre, vec3 novelCentre, float resolutionWeight) {
    vec3 toInput = inputCentre - point;
    vec3 toNovel = novelCentre - point;
    float di = length(toInput), dn = length(toNovel);
    float angle = 0.0;
    if (di > 0.0 && dn > 0.0) angle = acos(clamp(dot(toInput, toNovel) / (di * dn), -1.0, 1.0));
    float resolution = di > 0.0 ? max(0.0, di - dn) / di : 0.0;
    return angle + resolutionWeight * resolution;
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
    // Candidates pass the soft depth test; the others get an infinite penalty.
    const float kNone = 1e30;
    vec4 pen = vec4(kNone);
    int n = 0;
    for (int i = 0; i < kMaxLayers; ++i) {
        if (colour[i].a > 0.0 && depth[i] <= limit) {
            pen[i] = blendPenalty(point, frame.layers[i].centre.xyz, frame.novelCentre.xyz,
                                  frame.blend.y);
            ++n;
        }
    }
    // blendWeights(pen, n, k) without sorting: a candidate's rank is the number of
    // candidates before it in (penalty, index) order, the same order as the C++ sort.
    int k = clamp(int(frame.blend.z), 1, n);
    ivec4 rank = ivec4(0);
    float worst = 0.0;
    for (int i = 0; i < kMaxLayers; ++i) {
        if (pen[i] >= kNone) {
            rank[i] = kMaxLayers;
            continue;
        }
        worst = max(worst, pen[i]);
        for (int j = 0; j < kMaxLayers; ++j)
            if (pen[j] < kNone && (pen[j] < pen[i] || (pen[j] == pen[i] && j < i))) ++rank[i];
    }
    float thresh = worst + 1e-3;
    float best = kNone;
    for (int i = 0; i < kMaxLayers; ++i) {
        if (k < n && rank[i] == k) thresh = pen[i];
        if (rank[i] == 0) best = pen[i];
    }
    vec4 w = vec4(0.0);
    for (int i = 0; i < kMaxLayers; ++i)
        if (rank[i] < k) w[i] = thresh > 0.0 ? max(0.0, 1.0 - pen[i] / thresh) : 0.0;
    float sum = w.x + w.y + w.z + w.w;
    if (!(sum > 0.0)) {
        for (int i = 0; i < kMaxLayers; ++i) w[i] = rank[i] < k && pen[i] == best ? 1.0 : 0.0;
        sum = w.x + w.y + w.z + w.w;
    }
    w /= sum;
    vec3 rgb = w.x * colour[0].rgb + w.y * colour[1].rgb + w.z * colour[2].rgb +
               w.w * colour[3].rgb;
    int bestLayer = 0;
    for (int i = 0; i < kMaxLayers; ++i)
        if (rank[i] == 0) bestLayer = i;
    if (frame.blend.w > 0.5) {
        int label = clamp(int(colour[bestLayer].a * 4.0 + 0.5) - 1, 0, 2);
        rgb = mix(rgb, kTint[label], 0.6);
    }
    return vec4(rgb, 1.0);
}

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 l = ivec2(gl_LocalInvocationID.xy);
    ivec2 size = ivec2(frame.viewport.xy);
    if (l == ivec2(0)) tileHoles = 0u;
    barrier();
    // Every invocation reaches the barriers; those outside the image only skip the work.
    bool inside = all(lessThan(p, size));
    vec4 c = inside ? blendPixel(p) : vec4(0.0);
    if (inside) {
        imageStore(outputImage, p, c);
        if (c.a == 0.0) atomicAdd(tileHoles, 1u);
    }
    tile[l.y][l.x] = c;
    barrier();
    if (l == ivec2(0) && tileHoles > 0u) atomicAdd(holes, tileHoles);
    // Pull the half-size level: the 2x2 texels below, the image's last row and column
    // repeated at an odd size (as pullpush.comp's pull does for the coarser levels).
    if (all(lessThan(l, ivec2(8)))) {
        ivec2 q = ivec2(gl_WorkGroupID.xy) * 8 + l;
        if (all(lessThan(q, (size + 1) / 2))) {
            ivec2 last = min(ivec2(15), size - 1 - ivec2(gl_WorkGroupID.xy) * 16);
            vec4 sum = vec4(0.0);
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    ivec2 t = min(2 * l + ivec2(dx, dy), last);
                    sum += tile[t.y][t.x];
                }
            float a = min(1.0, sum.a);
            imageStore(level1, q, sum.a > 0.0 ? vec4(sum.rgb * (a / sum.a), a) : vec4(0.0));
        }
    }
}
