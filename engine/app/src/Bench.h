#pragma once
// --bench: frames per second and time per pass of every mode, rendered headless along the
// default walkthrough at the output size (no readback: what the window would draw).

#include "GpuContext.h"
#include "ViewerOptions.h"

namespace tessera::app {

Status runBench(const ViewerOptions& options, const RendererFactory& factory);

}  // namespace tessera::app
