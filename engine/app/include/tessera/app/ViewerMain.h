#pragma once
// tessera-view's entry point, with the renderer factory as a parameter so that tests can
// run the whole program in-process with a stand-in renderer.

#include "tessera/app/RendererFactory.h"

namespace tessera::app {

// Parses the command line, checks the inputs (package, path file) before starting the GPU,
// runs headless or windowed; prints one "error: <file>: <what>" line on failure.
// Returns the process exit code (0, 1 on errors, CLI11's codes on bad arguments).
int runViewer(int argc, const char* const* argv, const RendererFactory& factory);

}  // namespace tessera::app
