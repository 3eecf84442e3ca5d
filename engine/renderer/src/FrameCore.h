#pragma once
// The frame core (engine/frame, Vulkan-free: what a frame draws, shared with the web player)
// by the renderer's own names: the renderer uploads and records what it plans.

#include "tessera/frame/FrameUniforms.h"
#include "tessera/frame/SeamFill.h"
#include "tessera/frame/ViewChooser.h"
#include "tessera/frame/ViewData.h"
#include "tessera/frame/ViewDepthImage.h"
#include "tessera/frame/WarpSolve.h"
#include "tessera/frame/WarpVertex.h"
#include "tessera/renderer/Renderer.h"

namespace tessera::renderer {

using frame::checkLabels;
using frame::frameUniforms;
using frame::hostBytesOf;
using frame::kNoSeamOwner;
using frame::kSeamFillConfidence;
using frame::labelTexels;
using frame::loadViewData;
using frame::ModeBatches;
using frame::planarSuperpixelsDrawn;
using frame::rebuildBatches;
using frame::solveWarps;
using frame::SuperpixelDraw;
using frame::SuperpixelWarp;
using frame::ViewChooser;
using frame::ViewData;
using frame::ViewDepthImage;
using frame::WarpGpuData;
using frame::WarpVertex;

}  // namespace tessera::renderer
