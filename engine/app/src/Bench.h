#pragma once
// --bench: the frame time of every mode along the default walkthrough at the output size
// (no readback: what the window would draw). Modes are interleaved frame by frame (frame i
// in every mode, then frame i + 1), so machine noise hits them alike, after a warm-up. Each
// timed frame is recorded, submitted and waited for alone: its wall time, fence to fence,
// is that mode's frame latency (CPU recording + GPU), untouched by its neighbours. Prints
// the median, p90 and time per pass per mode and the ratios; --json and a box plot PNG.

#include "ViewerOptions.h"
#include "tessera/app/RendererFactory.h"

namespace tessera::app {

Status runBench(const ViewerOptions& options, const RendererFactory& factory);

// Where the box plot goes: --plot, else the --json path with ".png", else nowhere ("").
std::string benchPlotPath(const ViewerOptions& options);

}  // namespace tessera::app
