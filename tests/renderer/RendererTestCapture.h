#pragma once
// The renderer tests' synthetic capture (6 views of 320x224, 3 held out), synthesised and
// baked once per test process.
#include <filesystem>
#include <string>

#include "pipeline/Bake.h"
#include "synth/SynthCapture.h"

namespace tessera {

struct RendererCapture {
    std::filesystem::path dir, package;
    std::string error;
};

inline const RendererCapture& rendererCapture() {
    static const RendererCapture c = [] {
        namespace fs = std::filesystem;
        RendererCapture out;
        out.dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "capture";
        out.package = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "scene.tpk";
        synth::SynthOptions s;
        s.out = out.dir;
        s.views = 6;
        s.testViews = 3;
        s.width = 320;
        s.height = 224;
        s.samples = 2;
        if (auto r = synth::runSynth(s); !r) {
            out.error = r.error().message;
            return out;
        }
        if (auto r = baker::bakeCapture(out.dir, out.package, {}); !r) out.error = r.error().message;
        return out;
    }();
    return c;
}

}  // namespace tessera
