#pragma once
// `tessera-bake synth`: renders a procedural scene into a capture folder laid out exactly
// like a real one (images/, sparse/) plus exact ground truth (gt/). See
// assets/scenes/README.md for the layout, the class ids and the conventions.

#include <cstdint>
#include <filesystem>
#include <string>

#include "tessera/core/Result.h"

namespace tessera::synth {

struct SynthOptions {
    std::filesystem::path out;
    std::string scene = "street";  // a name in assets/scenes/ or a path to a .json recipe
    int views = 12;
    int testViews = 8;
    int width = 960, height = 640;
    uint64_t seed = 1;
    int samples = 4;  // anti-aliasing samples per pixel
    // Spacing of the SfM points' sampling grid, in pixels of a 960-pixel-wide image (scaled
    // with the width, so that the points per view do not depend on the image size). The
    // default gives many times the observations per view of a real capture: a larger spacing
    // makes a smaller capture, quicker to make and to read.
    double pointSpacing = 8;
    int threads = 0;  // 0: all cores
    // The lens the photos are taken through (synth/SynthLens.h): "pinhole", "simple-radial",
    // "opencv", or COLMAP's model name and coefficients.
    std::string lens = "pinhole";
};

struct SynthSummary {
    int views = 0, testViews = 0;
    size_t points = 0, observations = 0, outliers = 0;
    size_t primitives = 0;
    double seconds = 0;
    uint64_t outputBytes = 0;
};

// Checks the options (sizes, counts) and writes the capture, streaming: the memory it takes
// does not grow with the views (a batch of views is held at a time; the sparse model goes to
// its files as it is made). Output files are written atomically. An earlier synth output in
// `out` is replaced; any other non-empty folder is refused.
Result<SynthSummary> runSynth(const SynthOptions& options);

}  // namespace tessera::synth
