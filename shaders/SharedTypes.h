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

TESSERA_CONST kMaxLayers = 8;
// A layer fragment's superpixel word (QuadRecord::ids.x, the warp vertices' id): the
// superpixel id in the low kSuperpixelIdBits, its blend confidence (1..kFullConfidence,
// engine/renderer ViewData.h: from the bake's photo-consistency) in the bits above. The
// layer's alpha carries the confidence to the blend (LayerShade.glsl).
TESSERA_CONST kSuperpixelIdBits = 26;
TESSERA_CONST kFullConfidence = 63;
// The blend's visibility test: a fragment this many other views see past (at least; in
// frames of more layers half of the others) is empty space (ibr::kRefutingViews,
// ibr::refutingViews, ibr::refutedFragment).
TESSERA_CONST kRefutingViews = 2;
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
    vec4 exposure;  // rgb: the view's exposure (ViewInfo::exposure), 1 with it off
};

struct FrameUniforms {
    vec4 novelProj0, novelProj1, novelProj2;  // rows of K [R | t] of the novel camera
    vec4 novelRay0, novelRay1, novelRay2;     // rows of R^T K^-1: pixel -> world ray (z = 1)
    vec4 novelCentre;                         // xyz
    vec4 viewport;                            // width, height, near, layer count
    vec4 blend;  // relative depth tolerance, resolution weight, k, label tint (0/1)
    // x: 1 weighs the blend by the fragments' confidence, 0 ignores it; y: 1 makes a pixel's
    // opacity from its blended fragments' confidences (ibr::blendOpacity; the fill takes the
    // rest), 0 makes it 1; z: ibr::kOpacityFadePenalty; w: ibr::kAgreementMse, 0 for no
    // agreement factor in the opacity
    vec4 confidence;
    // x: 1 applies the blend's visibility test (ibr::blendVisibleSurfaceDepth), 0 not; y:
    // ibr::kRefutableConfidence; z: 1 draws the seam fill's fringes (RenderSettings::seamFill,
    // LayerShade.glsl), 0 not; w: the factor on a fringe fragment's confidence
    // (kSeamFillConfidence, engine/renderer SeamFill.h)
    vec4 visibility;
    // x: ibr::kEpipolePenalty (the blend weights' near-camera factor, ibr::epipoleFactor)
    vec4 epipole;
    // x: 1 samples the photos through the bicubic (RenderSettings::bicubic, LayerShade.glsl),
    // 0 bilinear
    vec4 sampling;
    // x: ibr::kLoneViewOpacity, or 1 without the lone view fill (RenderSettings::loneViewFill)
    vec4 lone;
    LayerCamera layers[kMaxLayers];
};

// A planar superpixel: its quad's world corners (xyz) and, in corner0.w, its id (as float
// bits are awkward in GLSL, the id is in `ids.x`).
struct QuadRecord {
    vec4 corner0, corner1, corner2, corner3;
    uvec4 ids;  // x: superpixel word (id and confidence, kSuperpixelIdBits)
};

// Per-draw constants of the layer passes.
struct LayerPush {
    uvec4 params;  // x: layer, y: first QuadRecord, z: label code (1 FPLAN, 2 PLAN, 3 SWARP, 4 MESH)
};

// The SWARP solve on the device (warp_solve.comp, engine/renderer/src/WarpGpuData.h): per
// view, built at load, one record per warp system; per frame only the camera changes.
// The solve is the explicit operator M (2V rows by 2K columns, computed in double at load):
// V' = V + M (p - s), p the projected samples, s their source positions. Its 2x2 blocks are
// scaled rotations, stored as (a, b) per vertex and sample, row-major by vertex.
struct WarpHeader {
    uvec4 samples;    // x: first sample, y: sample count, z: first vertex, w: vertex count
    uvec4 triangles;  // x: first triangle, y: triangle count, z: first operator float, w: superpixel word
};
struct WarpSampleRecord {
    vec4 point;   // xyz: world point relative to the view's camera centre
    vec4 source;  // xy: the sample in the source mesh (snapped into it)
};
struct WarpVertexRecord {
    vec4 source;  // xy: source pixel
    vec4 fronto;  // xyz: the vertex on the fronto-parallel plane, relative to the camera centre
};
TESSERA_CONST kWarpSolveGroup = 64;
// Per dispatch: the novel camera relative to the view's centre (rows of [R | R c + t]), its
// intrinsics, the draw list range and the plausibility bound.
struct WarpSolvePush {
    vec4 row0, row1, row2;
    vec4 intrinsics;  // fx, fy, cx, cy
    uvec4 draws;      // x: first draw (uvec4: warp, first output vertex), y: count
    vec4 bound;       // x: maxTriangleAreaRatio
};

// The output fill's push constant (fill_output.comp): x 1 fills the holes, 0 leaves them
// (alpha 0) and only lays the translucent pixels over the fill.
struct FillPush {
    uvec4 mode;
};

#ifdef __cplusplus
}  // namespace tessera::renderer::gpu
#endif
#undef TESSERA_CONST
#endif
