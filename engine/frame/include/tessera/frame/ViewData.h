#pragma once
// One input view decoded on the CPU: its image (RGBA8), label map, the planar quads of every
// mode grouped into one range per label, and per SWARP-capable superpixel a warp system
// factored once at load (per frame only the right-hand side changes). The labels only choose
// which batch each superpixel goes in: new labels (an editor's) rebuild the batches and the
// quad records, nothing else (rebuildBatches).

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "SharedTypes.h"
#include "tessera/core/Result.h"
#include "tessera/format/PackageReader.h"
#include "tessera/frame/ViewDepthImage.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/PackageCamera.h"
#include "tessera/ibr/Warp.h"

namespace tessera::frame {

// The records the shaders read (shaders/SharedTypes.h), by the name the renderer gives them.
namespace gpu = ::tessera::renderer::gpu;

// A layer fragment's superpixel word: `id` with its blend confidence code
// (ibr::blendConfidenceCode) above shaders/SharedTypes.h kSuperpixelIdBits.
uint32_t superpixelWord(uint32_t id, int confidenceCode);

struct SuperpixelWarp {
    uint32_t id = 0;
    uint32_t word = 0;  // superpixelWord of id and its SWARP confidence: what the batch draws
    ibr::WarpSystem system;
    std::vector<Eigen::Vector2d> sourceVertices;           // source pixels
    std::vector<std::array<uint32_t, 3>> triangles;        // into sourceVertices
    std::vector<Eigen::Vector3d> worldPoints;              // the samples', for targets/depth
    double sourceDepth = 0;  // median sample depth in the input view: the FPLAN fallback
};

// Where one mode's draws of a view are: quad ranges per planar label (MESH: its cells, each
// a quad of the same records), warps by index.
struct ModeBatches {
    uint32_t fplanFirst = 0, fplanCount = 0;
    uint32_t planFirst = 0, planCount = 0;
    uint32_t meshFirst = 0, meshCount = 0;  // cells
    uint32_t meshSuperpixels = 0;
    std::vector<uint32_t> warps;  // indices into ViewData::warps
    // The same warps for the device solve: a range of ViewData::warpDraws and the vertices
    // they write (3 per triangle, in this order).
    uint32_t warpDrawFirst = 0, warpDrawCount = 0, warpVertexCount = 0;
};

// Every warp system of a view as the device solve reads it (shaders/SharedTypes.h): built
// once at load (the dense operators computed in double, stored as float).
struct WarpGpuData {
    std::vector<gpu::WarpHeader> headers;  // per ViewData::warps entry
    std::vector<gpu::WarpSampleRecord> samples;
    std::vector<gpu::WarpVertexRecord> vertices;
    std::vector<gpu::uvec4> triangles;
    std::vector<float> operatorWeights;
    uint32_t outputVertices = 0;  // 3 per triangle of every warp: the largest mode's batch
};

// What a superpixel can be drawn with, whatever its label.
struct SuperpixelDraw {
    bool hasDepth = false;  // false: never drawn (no depth at all)
    bool hasPlane = false;
    int warp = -1;          // index into ViewData::warps, -1: no warp system
    std::array<std::array<float, 3>, 4> fplanQuad{}, planQuad{};
    uint32_t meshFirst = 0, meshCount = 0;  // its cells in ViewData::meshCells; 0: no MESH
    // Per method (FPLAN, PLAN, SWARP, MESH): its superpixelWord, id and blend confidence.
    std::array<uint32_t, 4> words{};
};

struct ViewData {
    uint32_t index = 0;
    ibr::Camera camera;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;        // width * height * 4
    std::vector<uint32_t> labelIds;   // width * height
    std::vector<uint32_t> seamOwners;  // width * height: seamFillOwners (SeamFill.h)
    std::vector<gpu::QuadRecord> quads;
    std::array<ModeBatches, 5> modes;  // by RenderMode
    std::vector<gpu::QuadRecord> meshCells;  // every MESH grid's cells, 3D corners
    std::vector<SuperpixelWarp> warps;
    WarpGpuData warpGpu;                // empty unless decoded for the device solve
    bool deviceWarp = false;            // warpGpu was built (loadViewData's deviceWarp)
    std::vector<gpu::uvec4> warpDraws;  // every mode's: (warp, first output vertex)
    std::vector<SuperpixelDraw> draws;  // per superpixel
    std::vector<uint8_t> labels;        // per superpixel: the labels the batches follow
    ViewDepthImage depthImage;          // its own depth, for the blend's visibility test
};

// Host memory a decoded view holds (its vectors and warp factors), for the loader's budget.
uint64_t hostBytesOf(const ViewData& view);

// The device solve's records of `view.warps` (its camera and systems must be set).
WarpGpuData buildWarpGpuData(const ViewData& view);

// Decodes view `view` of the package; errors name the package, the view and the problem.
// `labels`, when given, replace the package's (one per superpixel). `deviceWarp`: also build
// the device solve's records (warpGpu: its explicit operators cost about twice the rest of a
// view, host and GPU), which a renderer that only solves on the CPU never reads.
// Thread-safe (the reader is).
Result<std::shared_ptr<ViewData>> loadViewData(const format::PackageReader& reader, uint32_t view,
                                               const std::vector<uint8_t>* labels = nullptr,
                                               bool deviceWarp = true);

// Checks `labels`: one per superpixel of a view of `superpixels`, each a RenderLabel; `what`
// names the view in the error.
Status checkLabels(size_t superpixels, std::span<const uint8_t> labels, const std::string& what);
// Sets the view's labels and rebuilds its quad records and per-mode batches from them.
void rebuildBatches(ViewData& view, std::span<const uint8_t> labels);

// The label image as the layer passes read it (an RG32UI image, row-major): per pixel its
// superpixel (labelIds) and the one whose seam fill fringe holds it (seamOwners; kNoSeamOwner
// where none), interleaved, so that a fragment's mask test is one load. The renderer's other
// per-view uploads are the vectors as they are: rgba (RGBA8), quads (the quad buffer, every
// mode's batches; ModeBatches ranges index it, a MESH cell is a record as a quad is) and
// depthImage.nearest (R32F, depthImage.width x height).
std::vector<uint32_t> labelTexels(const ViewData& view);

}  // namespace tessera::frame
