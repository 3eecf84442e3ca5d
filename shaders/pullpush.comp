#version 450
// Pull-push hole filling over a chain of half-size levels (premultiplied colour, alpha =
// coverage). Pull: a level from the 2x2 texels below it. Push: a level's holes from the
// bilinearly sampled coarser level. The last push writes the output image.
#extension GL_GOOGLE_include_directive : require
#include "SharedTypes.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform image2D fine;
layout(set = 0, binding = 1, rgba16f) uniform image2D coarse;
layout(set = 0, binding = 2, rgba8) uniform writeonly image2D outputImage;
layout(push_constant) uniform Push { uvec4 params; } push;  // x: mode

vec4 fetchCoarse(ivec2 q) {
    return imageLoad(coarse, clamp(q, ivec2(0), imageSize(coarse) - 1));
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
    if (any(greaterThanEqual(p, imageSize(fine)))) return;
    vec4 c = imageLoad(fine, p);
    if (mode != kFillModeResolve && c.a < 1.0) {
        // Bilinear weights of the coarse texel centres around this fine texel's centre.
        vec2 f = (vec2(p) + 0.5) * 0.5 - 0.5;
        ivec2 q = ivec2(floor(f));
        vec2 t = f - vec2(q);
        vec4 up = mix(mix(fetchCoarse(q), fetchCoarse(q + ivec2(1, 0)), t.x),
                      mix(fetchCoarse(q + ivec2(0, 1)), fetchCoarse(q + ivec2(1, 1)), t.x), t.y);
        c += (1.0 - c.a) * up;
    }
    if (mode == kFillModePush) {
        imageStore(fine, p, c);
        return;
    }
    vec4 outColour = c.a > 0.0 ? vec4(c.rgb / c.a, 1.0) : vec4(0.0);
    imageStore(outputImage, p, clamp(outColour, 0.0, 1.0));
}
