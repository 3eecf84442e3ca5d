#pragma once
// The command-line flags tessera-view and tessera-edit both take, declared once so that the
// two programs spell, default and explain them alike: the Vulkan device and its validation
// layers, and the frame rate the window's dynamic resolution holds.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>

#include "tessera/shell/GpuContext.h"

namespace tessera::shell {

struct SharedFlags {
    std::optional<uint32_t> device;  // --device N; none: the best device
    bool validation = false;         // --validation: Vulkan validation layers on
    // The window's dynamic resolution holds this frame rate (--target-fps; off with
    // --no-dynamic-resolution). Scripted runs (screenshots) always render at full resolution.
    double targetFps = 30;
    bool dynamicResolution = true;

    // The device choice and validation for createInstance and createDevice.
    GpuContextOptions gpuContextOptions() const;
};

// Adds --target-fps, --no-dynamic-resolution, --validation and --device to `app`, bound to
// `flags`.
void addSharedFlags(CLI::App& app, SharedFlags& flags);

}  // namespace tessera::shell
