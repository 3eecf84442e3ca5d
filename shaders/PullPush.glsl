// Pull-push hole filling over a chain of half-size levels:
// premultiplied colour, alpha = coverage. One shader per step (fill_pull*.comp,
// fill_push.comp, fill_output.comp), each image readonly or writeonly where it can be: on
// lavapipe one shader holding every step behind a mode switch, its images read-write, is
// slower than each step's own shader.
#include "SharedTypes.h"

#ifndef TESSERA_WEB
layout(local_size_x = kFillTile, local_size_y = kFillTile) in;
#endif

// Pull: the mean colour of the covered texels in a 2x2 block, alpha saturated at 1.
vec4 pulled(vec4 sum) {
    float a = min(1.0, sum.a);
    return sum.a > 0.0 ? vec4(sum.rgb * (a / sum.a), a) : vec4(0.0);
}

#ifdef PULL_PUSH_COARSE
// Push: the coarse level bilinearly at the centre of fine texel p. The including shader
// declares the image PULL_PUSH_COARSE names before the include.
// The web build's fragment passes read it as a texture (WebGL2 has no storage images).
#ifdef TESSERA_WEB
vec4 coarseAt(ivec2 q) {
    return texelFetch(PULL_PUSH_COARSE,
                      clamp(q, ivec2(0), textureSize(PULL_PUSH_COARSE, 0) - 1), 0);
}
#else
vec4 coarseAt(ivec2 q) {
    return imageLoad(PULL_PUSH_COARSE, clamp(q, ivec2(0), imageSize(PULL_PUSH_COARSE) - 1));
}
#endif
vec4 upsampled(ivec2 p) {
    vec2 f = (vec2(p) + 0.5) * 0.5 - 0.5;
    ivec2 q = ivec2(floor(f));
    vec2 t = f - vec2(q);
    return mix(mix(coarseAt(q), coarseAt(q + ivec2(1, 0)), t.x),
               mix(coarseAt(q + ivec2(0, 1)), coarseAt(q + ivec2(1, 1)), t.x), t.y);
}
#endif
