// libFuzzer target for camera path JSON (tessera-view --path, the editor's path panel). A
// path that loads is used as tessera-view uses it: frames counted at 30 fps, poses sampled
// along it and turned into cameras, and saved back to JSON, which must load again.
#include <cstdio>
#include <cstdlib>

#include "tessera/ibr/CameraPath.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace tessera::ibr;
    const auto json = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded()) return 0;
    auto path = CameraPath::fromJson(json, "fuzz.json");
    if (!path) return 0;
    (void)path->frameCount(30.0);
    for (int i = 0; i <= 8; ++i) {
        const double t = path->startTime() + path->duration() * i / 8.0;
        (void)path->cameraAt(t, 64, 48);
    }
    auto again = CameraPath::fromJson(path->toJson(), "fuzz.json (saved)");
    if (!again) {
        std::fprintf(stderr, "a loaded path does not load again once saved: %s\n",
                     again.error().message.c_str());
        std::abort();
    }
    return 0;
}
