// Structs shared by the renderer's shaders and engine/renderer (C++): one definition, so the
// two sides cannot drift apart. std140/std430 friendly: only vec4 / uvec4 members.
#ifndef TESSERA_SHADERS_SHARED_TYPES_H
#define TESSERA_SHADERS_SHARED_TYPES_H

#ifdef __cplusplus
#include <array>
#include <cstdint>
namespace tessera::renderer::gpu {
using vec4 = std::array<float, 4>;
using uvec4 = std::array<uint32_t, 4>;
#define TESSERA_CONST inline constexpr int
#else
#define TESSERA_CONST const int
#endif

TESSERA_CONST kMaxLayers = 4;
// fill_pull_output.comp flags the 16x16 tiles of the output that hold a hole,
// fill_list_tiles.comp lists them, the output fill runs on those only. Hole tile buffer:
// uvec4 (indirect dispatch x, y, z; the output's hole count), then one flag word per tile,
// then the list of tile indices (the first dispatch.x are set).
TESSERA_CONST kFillTile = 16;
TESSERA_CONST kHoleTilesHeaderWords = 4;

// One input view as a layer sees it: world -> its pixels (rows of K [R | t]).
struct LayerCamera {
    vec4 proj0, proj1, proj2;
    vec4 centre;  // xyz: camera centre (world)
    vec4 size;    // width, height, 1/width, 1/height
};

struct FrameUniforms {
    vec4 novelProj0, novelProj1, novelProj2;  // rows of K [R | t] of the novel camera
    vec4 novelRay0, novelRay1, novelRay2;     // rows of R^T K^-1: pixel -> world ray (z = 1)
    vec4 novelCentre;                         // xyz
    vec4 viewport;                            // width, height, near, layer count
    vec4 blend;  // relative depth tolerance, resolution weight, k, label tint (0/1)
    LayerCamera layers[kMaxLayers];
};

// A planar superpixel: its quad's world corners (xyz) and, in corner0.w, its id (as float
// bits are awkward in GLSL, the id is in `ids.x`).
struct QuadRecord {
    vec4 corner0, corner1, corner2, corner3;
    uvec4 ids;  // x: superpixel id
};

// Per-draw constants of the layer passes.
struct LayerPush {
    uvec4 params;  // x: layer, y: first QuadRecord, z: label code (1 FPLAN, 2 PLAN, 3 SWARP)
};

#ifdef __cplusplus
}  // namespace tessera::renderer::gpu
#endif
#undef TESSERA_CONST
#endif
