// Opening a package of many views (issue 14, "the runtime at scale"): the mapping, the
// header and TOC checks, and every view's camera -- what tessera-view reads before its first
// frame, beyond which views stream. Packages of 100, 2000 and 10,000 views, each view a
// camera, a 2 KB image and its labels (the per-view chunks at open are the cameras alone).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageWriter.h"

using namespace tessera::format;
namespace fs = std::filesystem;

namespace {

const fs::path& packageOf(int views) {
    static std::map<int, fs::path> made;
    auto it = made.find(views);
    if (it != made.end()) return it->second;
    const fs::path path = fs::temp_directory_path() / ("tessera-bench-open-" + std::to_string(views) + ".tpk");
    PackageWriter writer;
    for (int v = 0; v < views; ++v) {
        ViewContent view;
        view.camera.name = "view_" + std::to_string(v) + ".jpg";
        view.camera.width = 320;
        view.camera.height = 214;
        view.camera.fx = view.camera.fy = 250;
        view.camera.cx = 160;
        view.camera.cy = 107;
        view.camera.translation = {-0.5 * v, 0, 0};
        ColourImage image;
        image.width = 320;
        image.height = 214;
        image.bytes.assign(2048, std::byte{0x5a});
        view.image = image;
        view.labels = std::vector<uint8_t>(200, uint8_t(v % 3));
        writer.addView(std::move(view));
    }
    if (!writer.write(path).ok()) std::abort();
    return made.emplace(views, path).first->second;
}

void BM_OpenPackage(benchmark::State& state) {
    const fs::path& path = packageOf(int(state.range(0)));
    for (auto _ : state) {
        auto reader = PackageReader::open(path);
        if (!reader) state.SkipWithError(reader.error().message.c_str());
        for (uint32_t v = 0; v < reader->viewCount(); ++v) {
            auto camera = reader->camera(v);
            benchmark::DoNotOptimize(camera);
        }
    }
    state.counters["views"] = double(state.range(0));
    state.counters["MB"] = double(fs::file_size(path)) / 1e6;
}
BENCHMARK(BM_OpenPackage)->Arg(100)->Arg(2000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
