#include "tessera/shell/SharedFlags.h"

namespace tessera::shell {

GpuContextOptions SharedFlags::gpuContextOptions() const {
    GpuContextOptions options;
    options.deviceIndex = device;
    options.validation = validation;
    return options;
}

void addSharedFlags(CLI::App& app, SharedFlags& f) {
    app.add_option("--target-fps", f.targetFps,
                   "Window: while the camera moves, render the scene at a lower internal resolution "
                   "(upscaled) to hold this frame rate; full resolution once it stops, and always in "
                   "scripted runs (--screenshot and the like)")
        ->check(CLI::Range(1.0, 1000.0))
        ->capture_default_str();
    app.add_flag("!--no-dynamic-resolution", f.dynamicResolution,
                 "Window: always render the scene at full resolution");
    app.add_flag("--validation", f.validation,
                 "Enable the Vulkan validation layers (synchronisation checks included)");
    app.add_option("--device", f.device, "Vulkan device index (default: the best device; a discrete GPU first)");
}

}  // namespace tessera::shell
