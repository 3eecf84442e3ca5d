#pragma once
// A frame's uniform block (shaders/SharedTypes.h gpu::FrameUniforms, std140 as the shaders
// read it): the novel camera, the output size, the blend and fill settings and one camera per
// layer. The Vulkan renderer copies it into its uniform buffer; the web player into its UBO.

#include <array>
#include <cstdint>
#include <span>

#include "tessera/frame/RenderSettings.h"
#include "tessera/frame/ViewData.h"
#include "tessera/ibr/Camera.h"

namespace tessera::frame {

// The uniforms of a frame of `novel` at width x height drawing `layers` (the chosen views,
// one per layer, at most gpu::kMaxLayers) whose photos have `exposures` (ViewInfo::exposure,
// one per layer; used where settings.exposureAgreement). `spacing`: ViewChooser::spacing (the
// near plane is a thousandth of it).
gpu::FrameUniforms frameUniforms(const ibr::Camera& novel, uint32_t width, uint32_t height,
                                 double spacing, const RenderSettings& settings,
                                 std::span<const ViewData* const> layers,
                                 std::span<const std::array<float, 3>> exposures);

// The superpixels the layers' planar batches draw in `mode`, per label FPLAN, PLAN, SWARP,
// MESH (FrameStats::superpixelsDrawn); SWARP's is 0 here: it counts those the warp solve
// places (solveWarps' return, or the device solve's draws).
std::array<uint32_t, 4> planarSuperpixelsDrawn(std::span<const ViewData* const> layers, RenderMode mode);

}  // namespace tessera::frame
