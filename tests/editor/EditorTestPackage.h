#pragma once
// A tiny synthetic capture (4 views of 192x128) baked once per test process.
#include <filesystem>
#include <string>

#include "pipeline/Bake.h"
#include "synth/SynthCapture.h"

namespace tessera::editor {

struct TestPackage {
    std::filesystem::path dir, package;
    std::string error;
};

inline const TestPackage& testPackage() {
    static const TestPackage b = [] {
        namespace fs = std::filesystem;
        TestPackage out;
        out.dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "editor";
        fs::remove_all(out.dir);
        fs::create_directories(out.dir);
        synth::SynthOptions s;
        s.out = out.dir / "capture";
        s.views = 4;
        s.testViews = 1;
        s.width = 192;
        s.height = 128;
        s.samples = 1;
        if (auto r = synth::runSynth(s); !r) {
            out.error = r.error().message;
            return out;
        }
        out.package = out.dir / "scene.tpk";
        if (auto r = baker::bakeCapture(s.out, out.package, {}); !r) out.error = r.error().message;
        return out;
    }();
    return b;
}

}  // namespace tessera::editor
