#pragma once
// The web suites' scene: the synthetic street, small (4 input views, so that every frame
// draws all of them and a corrupt view file is always read), baked once per process.

#include <filesystem>
#include <string>
#include <vector>

#include "bake/Bake.h"
#include "support/SynthTestCapture.h"
#include "tessera/format/PackageReader.h"

namespace tessera::web::test {

namespace fs = std::filesystem;

struct HeldOut {
    std::string name;
    fs::path photo;
};

struct WebTestScene {
    fs::path dir;
    fs::path package;
    std::string error;  // empty when the scene is ready
    std::vector<std::string> views;  // input view names
    std::vector<HeldOut> heldOut;
};

inline const WebTestScene& webTestScene() {
    static const WebTestScene s = [] {
        WebTestScene out;
        out.dir = tessera::test::processFolder("web", "scene");
        const auto capture = tessera::test::synthTestCapture(
            {.views = 4, .testViews = 2, .width = 240, .height = 160, .samples = 1, .seed = 1}, out.dir);
        if (!capture) {
            out.error = capture.error().message;
            return out;
        }
        out.package = out.dir / "street.tpk";
        if (auto r = baker::bakeCapture(*capture, out.package, {}); !r) {
            out.error = r.error().message;
            return out;
        }
        auto reader = format::PackageReader::open(out.package);
        if (!reader) {
            out.error = reader.error().message;
            return out;
        }
        for (uint32_t v = 0; v < reader->viewCount(); ++v) out.views.push_back(reader->camera(v)->name);
        const auto meta = reader->metadata();
        if (!meta) {
            out.error = meta.error().message;
            return out;
        }
        for (const auto& test : meta->at("test_cameras"))
            out.heldOut.push_back({test.at("name").get<std::string>(), test.at("image").get<std::string>()});
        return out;
    }();
    return s;
}

}  // namespace tessera::web::test
