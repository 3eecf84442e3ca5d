#pragma once
// --eval: every held-out camera recorded in the package, rendered in every mode at its
// camera's size and compared with its photo (PSNR, SSIM, hole-filled fraction, frame time);
// the table on stdout, --json for scripts, --report DIR for people (EvalReport.h).

#include "ViewerOptions.h"
#include "tessera/app/RendererFactory.h"

namespace tessera::app {

Status runEval(const ViewerOptions& options, const RendererFactory& factory);

}  // namespace tessera::app
