// Shared by the layer passes: the frame's uniforms and the view's textures (set 1).
#include "SharedTypes.h"

layout(set = 0, binding = 0, std140) uniform Frame { FrameUniforms frame; };
layout(set = 1, binding = 0) uniform sampler2D viewImage;
// Per source pixel: x its superpixel, y the superpixel whose seam fill fringe holds it
// (engine/renderer SeamFill.h; 0xffffffff for none).
#ifdef TESSERA_WEB
// WebGL2 has no storage images: the label map is an integer texture read texel by texel.
layout(set = 1, binding = 1) uniform usampler2D viewLabels;
#define TESSERA_LOAD_LABELS(p) texelFetch(viewLabels, p, 0)
#else
layout(set = 1, binding = 1, rg32ui) uniform readonly uimage2D viewLabels;
#define TESSERA_LOAD_LABELS(p) imageLoad(viewLabels, p)
#endif
layout(push_constant) uniform Push { LayerPush push; };

// Clip position of a point at novel pixel (u, v) * z and camera depth z (reversed depth:
// near / z in [0, 1], larger is nearer).
vec4 clipFromPixelTimesDepth(vec3 p) {
    return vec4(2.0 * p.x / frame.viewport.x - p.z, 2.0 * p.y / frame.viewport.y - p.z,
                frame.viewport.z, p.z);
}
