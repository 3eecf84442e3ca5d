#pragma once
// A tiny synthetic capture (4 views of 192x128) baked once per test process, in a folder of
// the process's own.
#include <filesystem>
#include <string>

#include "bake/Bake.h"
#include "support/SynthTestCapture.h"

namespace tessera::editor {

struct TestPackage {
    std::filesystem::path dir, package;
    std::string error;
};

inline const TestPackage& testPackage() {
    static const TestPackage b = [] {
        namespace fs = std::filesystem;
        TestPackage out;
        out.dir = test::processFolder("editor", "scene");
        const auto capture = test::synthTestCapture(
            {.views = 4, .testViews = 1, .width = 192, .height = 128, .samples = 1, .seed = 1}, out.dir);
        if (!capture) {
            out.error = capture.error().message;
            return out;
        }
        out.package = out.dir / "scene.tpk";
        if (auto r = baker::bakeCapture(*capture, out.package, {}); !r) out.error = r.error().message;
        return out;
    }();
    return b;
}

}  // namespace tessera::editor
