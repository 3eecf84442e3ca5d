#pragma once
// The densify suites' shared fixture: one small synthetic capture, densified once per
// process (single-process, full size), and scratch folders under the test output.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "densify/Densify.h"
#include "support/SynthTestCapture.h"
#include "tessera/core/Progress.h"

namespace tessera::test {

inline std::filesystem::path scratch(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(TESSERA_TEST_OUTPUT_DIR) / "densify" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

struct Densified {
    std::filesystem::path capture;
    densify::DensifySummary summary;
};

inline const Densified& densified() {
    static const Densified d = [] {
        Progress::setQuiet(true);
        Densified out;
        auto capture = synthTestCapture(
            {.views = 6, .testViews = 1, .width = 240, .height = 160, .samples = 2, .seed = 1},
            processFolder("densify", "synthetic"));
        if (!capture) throw std::runtime_error(capture.error().message);
        out.capture = *capture;
        densify::DensifyOptions o;
        o.capture = out.capture;
        o.maxSize = 0;
        auto r = densify::runDensify(o);
        if (!r) throw std::runtime_error(r.error().message);
        out.summary = *r;
        return out;
    }();
    return d;
}

}  // namespace tessera::test
