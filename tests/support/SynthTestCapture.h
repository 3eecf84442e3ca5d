#pragma once
// The synthetic street as the suites' test capture: one helper for every fixture that
// synthesises a capture for its tests, in a folder of the calling process's own. Suites run
// side by side (ctest --parallel), and one would otherwise remove and rewrite a capture that
// another is reading.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "synth/SynthCapture.h"
#include "tessera/core/Result.h"

namespace tessera::test {

// What the suites' captures differ in; every other setting is synth's default (the street
// recipe, all cores: the bytes do not depend on the threads). Every field is named at the
// call, so that a capture reads as its `tessera-bake synth` flags.
struct SynthTestCapture {
    int views;      // --views
    int testViews;  // --test-views
    int width;      // --size WIDTHx...
    int height;     // --size ...xHEIGHT
    int samples;    // --samples
    uint64_t seed;  // --seed
};

// <test output>/<area>/<name>-<pid>, created empty: a scratch folder of this process's own.
inline std::filesystem::path processFolder(const std::string& area, const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::path(TESSERA_TEST_OUTPUT_DIR) / area / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Synthesises the capture into <folder>/capture and returns that path.
inline Result<std::filesystem::path> synthTestCapture(const SynthTestCapture& capture,
                                                      const std::filesystem::path& folder) {
    synth::SynthOptions options;
    options.out = folder / "capture";
    options.views = capture.views;
    options.testViews = capture.testViews;
    options.width = capture.width;
    options.height = capture.height;
    options.samples = capture.samples;
    options.seed = capture.seed;
    TESSERA_CHECK(synth::runSynth(options));
    return options.out;
}

}  // namespace tessera::test
