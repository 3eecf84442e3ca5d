#pragma once
// The per-frame SWARP work on the device (shaders/warp_solve.comp): one dispatch per layer,
// a workgroup per warped superpixel, writing the view's warp triangle list that the warp
// batch then draws. WarpSolve.h is the CPU reference it matches.

#include <vulkan/vulkan.h>

#include "FrameCore.h"
#include "GpuView.h"
#include "RendererPipelines.h"
#include "tessera/ibr/Camera.h"

namespace tessera::renderer {

// Before the frame's dispatches: the last frames' warp draws and solves are done with the
// scratch and output buffers.
void warpSolveBarrierBefore(VkCommandBuffer cmd);
// Records the solve of `batches`' warps of `view` for `novel` (nothing when it has none).
void recordWarpSolve(VkCommandBuffer cmd, const RendererPipelines& pipelines, const GpuView& gpu,
                     const ViewData& view, const ModeBatches& batches, const ibr::Camera& novel);
// After them: the warp batches' vertex input reads what they wrote.
void warpSolveBarrierAfter(VkCommandBuffer cmd);

}  // namespace tessera::renderer
