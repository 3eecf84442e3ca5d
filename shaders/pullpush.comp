#version 450
// Pull-push hole filling over a chain of half-size levels (premultiplied colour, alpha =
// coverage); the blend wrote the output and the first, half-size level. Pull: a level from
// the 2x2 texels below it. Push: a level's holes from the bilinearly sampled coarser level.
// Output: the output's holes (alpha 0) from the filled half-size level, the same way.
#extension GL_GOOGLE_include_directive : require
#include "SharedTypes.h"

layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0, rgba16f) uniform image2D fine;
layout(set = 0, binding = 1, rgba16f) uniform image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform image2D outputImage;
layout(push_constant) uniform Push { uvec4 params; } push;  // x: mode

vec4 fetchCoarse(ivec2 q) {
    return imageLoad(coarse, clamp(q, ivec2(0), imageSize(coarse) - 1));
}

// The coarse level bilinearly at the centre of fine texel p.
vec4 upsampled(ivec2 p) {
    vec2 f = (vec2(p) + 0.5) * 0.5 - 0.5;
    ivec2 q = ivec2(floor(f));
    vec2 t = f - vec2(q);
    return mix(mix(fetchCoarse(q), fetchCoarse(q + ivec2(1, 0)), t.x),
               mix(fetchCoarse(q + ivec2(0, 1)), fetchCoarse(q + ivec2(1, 1)), t.x), t.y);
}

void main() {
    int mode = int(push.params.x);
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (mode == kFillModePull) {
        if (any(greaterThanEqual(p, imageSize(coarse)))) return;
        ivec2 size = imageSize(fine);
        vec4 sum = vec4(0.0);
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
                ivec2 q = min(2 * p + ivec2(dx, dy), size - 1);
                sum += imageLoad(fine, q);
            }
        // Alpha saturates at 1; colour keeps the mean of the covered texels.
        float a = min(1.0, sum.a);
        imageStore(coarse, p, sum.a > 0.0 ? vec4(sum.rgb * (a / sum.a), a) : vec4(0.0));
        return;
    }
    if (mode == kFillModePush) {
        if (any(greaterThanEqual(p, imageSize(fine)))) return;
        vec4 c = imageLoad(fine, p);
        if (c.a < 1.0) imageStore(fine, p, c + (1.0 - c.a) * upsampled(p));
        return;
    }
    // Output: covered pixels keep the blend's colour; a hole takes the filled coarse colour.
    if (any(greaterThanEqual(p, imageSize(outputImage)))) return;
    if (imageLoad(outputImage, p).a > 0.0) return;
    vec4 c = upsampled(p);
    imageStore(outputImage, p, c.a > 0.0 ? clamp(vec4(c.rgb / c.a, 1.0), 0.0, 1.0) : vec4(0.0));
}
