#pragma once
// The selective IBR renderer: streams a scene package's views
// to the GPU and renders novel views of it. Contract shared by the viewer application, the
// editor and the evaluation; the implementation lives in engine/renderer/src.
//
// A frame: choose input views near the camera (4 by default, up to kMaxViewsPerFrame: of the
// nearest by ibr::selectViews, those that together cover the image, ibr/ViewCoverage.h); draw each chosen view's superpixels into its own layer (colour +
// depth) in one batch per label — FPLAN and PLAN as quads with projective texturing from the
// input image, masked by the superpixel's pixels in the label map; SWARP as meshes warped for
// the current camera (ibr::WarpSystem, factored at load time; only the right-hand side
// changes per frame, solved on the device or on CPU threads); blend the layers per
// pixel (soft depth test, ULR angle + resolution weights, ibr/BlendWeights.h mirrored in
// GLSL); fill the remaining holes (pull-push); the result is an RGBA8 image of the requested
// size.

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/frame/RenderSettings.h"
#include "tessera/frame/TestCamera.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Lens.h"

namespace tessera::vk {
class Device;
}

namespace tessera::renderer {

// The frame core's names, the renderer's own (engine/frame: Vulkan-free, shared with the
// web player).
using frame::kAllModes;
using frame::kMaxViewsPerFrame;
using frame::modeFromName;
using frame::modeName;
using frame::RenderMode;
using frame::RenderSettings;
using frame::TestCamera;
using frame::WarpSolve;

struct RendererOptions {
    uint64_t gpuBudgetBytes = 1024ull << 20;  // --gpu-budget: resident views are evicted (LRU)
    // --host-budget: decoded views beyond it are dropped (LRU), except those drawn or
    // resident on the GPU; a long walk holds a bounded set, whatever the view count.
    uint64_t hostBudgetBytes = 2048ull << 20;
    // --layers: input views drawn per frame, each into its own layer, 1 to kMaxViewsPerFrame;
    // 0 (the default): ibr::defaultLayerCount, from how the capture's cameras turn (4 where
    // their axes are near parallel, 8 where they turn around the scene).
    int viewsPerFrame = 0;
    // --coverage-weight: how much what a view adds to the image's coverage counts in the
    // frame's view choice (ibr/ViewCoverage.h), in viewScore units for the whole image; 0:
    // the nearest views only (the paper's choice).
    double coverageWeight = 1.0;
    int loaderThreads = 0;  // 0: hardware concurrency - 1 (at least 1)
    // Where frames may solve SWARP. The device solve's data (explicit operators: most of a
    // resident view's GPU memory) is decoded and uploaded only
    // when frames may use it: Device, or Auto on a GPU. Frames can always solve on the CPU;
    // a frame that asks for the device solve of a renderer opened without it fails.
    WarpSolve warpSolve = WarpSolve::Auto;
};

// What happened in the last frame: for the debug panel, --bench and tests.
struct FrameStats {
    // Input view indices, -1 = none.
    std::array<int, kMaxViewsPerFrame> viewsUsed{-1, -1, -1, -1, -1, -1, -1, -1};
    std::array<uint32_t, 4> superpixelsDrawn{};     // per label FPLAN, PLAN, SWARP, MESH
    // GPU time per pass in milliseconds (0 when timestamps are unsupported).
    // The layers: per layer one render pass, cleared, its planar batches, its warp batch.
    double gpuLayersMs = 0, gpuBlendMs = 0, gpuHoleFillMs = 0, gpuTotalMs = 0;
    double gpuWarpSolveMs = 0;  // the SWARP solve's dispatches (when it runs on the device)
    // CPU time per stage in milliseconds.
    double cpuSelectMs = 0, cpuWarpSolveMs = 0, cpuRecordMs = 0;
    // Fraction of output pixels that needed hole filling.
    double holeFraction = 0;
    // Fragment shader invocations (pipeline statistics; fragmentsCounted false where the
    // device has none): per layer its planar and warp batches, and the blend, of a frame of
    // fragmentPixels output pixels and fragmentLayers layers drawn. Fragments per pixel over
    // 1 in a layer is overdraw. (From the same frame as the GPU times.)
    bool fragmentsCounted = false;
    int fragmentLayers = 0;
    std::array<uint64_t, kMaxViewsPerFrame> planarFragments{}, warpFragments{};
    uint64_t blendFragments = 0, fragmentPixels = 0;
    // Streaming state.
    int residentViews = 0, pendingLoads = 0, failedViews = 0;
    uint64_t gpuBytesResident = 0;
    int decodedViews = 0;          // held on the host
    uint64_t hostBytesResident = 0;  // what they hold
    uint64_t viewsDecoded = 0;     // decodes since open (a view dropped and decoded again counts twice)
};

// One input view's identity, as the package records it.
struct ViewInfo {
    std::string name;
    ibr::Camera camera;
    // Its photo's exposure relative to the capture's (R, G, B), as the bake estimated it from
    // the tracks (package metadata "exposure"); 1 for packages without it.
    std::array<float, 3> exposure{1.0f, 1.0f, 1.0f};
};

class Renderer {
public:
    virtual ~Renderer() = default;

    // Opens the package (memory-mapped; nothing decoded yet). Errors name the file.
    static Result<std::unique_ptr<Renderer>> open(vk::Device& device,
                                                  const std::filesystem::path& package,
                                                  const RendererOptions& options = {});

    virtual const std::vector<ViewInfo>& views() const = 0;
    virtual const std::vector<TestCamera>& testCameras() const = 0;
    // Input views each frame draws (RendererOptions::viewsPerFrame, or the count chosen for
    // the capture when that was 0).
    virtual int viewsPerFrame() const = 0;
    // Views that failed to decode, with the reason. Once one has, every frame and
    // waitForViews() fail with that reason: a corrupt package is an error, never skipped.
    virtual std::vector<std::string> failedViews() const = 0;

    // Starts loading the views this camera will need (nearest first); never blocks.
    virtual void prefetch(const ibr::Camera& camera) = 0;
    // Blocks until the views this camera needs are resident (headless and tests, for
    // deterministic output); windowed rendering never calls it.
    virtual Status waitForViews(const ibr::Camera& camera) = 0;

    // Records a frame of `camera` (its intrinsics give the output size) into `cmd`, with
    // the views resident now. Afterwards output() holds the frame in
    // VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL (sampled by the UI or copied for readback).
    // Call once per frame of a vk::FrameRing (device.framesInFlight() slots), after its
    // begin(): the renderer cycles its per-frame buffers (uniforms, warp vertices, staging,
    // timestamps) in the same order and relies on that fence wait.
    virtual Status recordFrame(VkCommandBuffer cmd, const ibr::Camera& camera,
                               const RenderSettings& settings) = 0;
    virtual VkImage outputImage() const = 0;
    virtual VkImageView outputView() const = 0;
    virtual FrameStats lastStats() const = 0;

    // Replaces view `view`'s labels (one per superpixel, as the package's LABELS chunk: an
    // editor's edits). Only the view's per-label batches are rebuilt (its image, label map and
    // warp systems stay; a resident view gets a new quad buffer in the next recordFrame), so
    // the next frame draws and tints with them. Errors name the view: bad index, count or
    // label value (nothing changes then).
    // (Stand-in renderers in tests keep the default: they cannot.)
    virtual Status setViewLabels(uint32_t view, std::span<const uint8_t> labels) {
        (void)labels;
        return makeError("renderer: view {}: this renderer cannot take new labels", view);
    }

    // For tests (the CPU and device SWARP paths agree): the novel-image positions of the
    // vertices the last frame's SWARP batch of layer `layer` drew, in drawing order, without
    // the superpixels it did not draw. Call after the frame finished (renderToPixels); blocks.
    virtual Result<std::vector<std::array<float, 2>>> lastWarpVertices(int layer) {
        return makeError("renderer: layer {}: this renderer keeps no warp vertices", layer);
    }

    // Convenience for headless use: waits for the views, records, submits, waits, reads back
    // tightly packed RGBA8 (width * height * 4 bytes, rows top to bottom).
    virtual Result<std::vector<uint8_t>> renderToPixels(const ibr::Camera& camera,
                                                        const RenderSettings& settings) = 0;
};

}  // namespace tessera::renderer
