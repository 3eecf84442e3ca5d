#pragma once
// The renderer tests' synthetic capture (6 views of 320x224, 3 held out), synthesised and
// baked once per test process, in a folder of the process's own.
#include <filesystem>
#include <string>

#include "bake/Bake.h"
#include "support/SynthTestCapture.h"

namespace tessera {

struct RendererCapture {
    std::filesystem::path dir, package;
    std::string error;
};

inline const RendererCapture& rendererCapture() {
    static const RendererCapture c = [] {
        namespace fs = std::filesystem;
        RendererCapture out;
        const fs::path folder = test::processFolder("renderer", "scene");
        out.package = folder / "scene.tpk";
        const auto capture = test::synthTestCapture(
            {.views = 6, .testViews = 3, .width = 320, .height = 224, .samples = 2, .seed = 1}, folder);
        if (!capture) {
            out.error = capture.error().message;
            return out;
        }
        out.dir = *capture;
        if (auto r = baker::bakeCapture(out.dir, out.package, {}); !r) out.error = r.error().message;
        return out;
    }();
    return c;
}

}  // namespace tessera
