// Opening a package of many views: the mapping, the header and TOC checks, and every view's
// camera -- what tessera-view reads before its first frame, beyond which views stream. Packages of 100, 2000 and 10,000 views, each view a
// camera, a 2 KB image and its labels (the per-view chunks at open are the cameras alone).
// The counters heap_KB and mapped_KB are what one open package adds to the process's resident
// memory, measured once outside the timed loop: the heap it allocates (glibc's mallinfo2: in
// use, mmapped chunks included) and the pages of the mapping it touched (RssFile: clean
// page-cache pages, which the kernel maps up to 64 KB around each fault and can reclaim).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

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

// Heap in use and file-backed resident memory of this process, in KB.
std::pair<double, double> residentKB() {
    const struct mallinfo2 heap = mallinfo2();
    std::ifstream status("/proc/self/status");
    std::string key;
    double file = 0, value = 0;
    while (status >> key)
        if (key == "RssFile:" && status >> value) file = value;
    return {double(heap.uordblks + heap.hblkhd) / 1024.0, file};
}

void BM_OpenPackage(benchmark::State& state) {
    const fs::path& path = packageOf(int(state.range(0)));
    double heapKB = 0, mappedKB = 0;
    {
        const auto before = residentKB();
        auto reader = PackageReader::open(path);
        if (!reader) std::abort();
        for (uint32_t v = 0; v < reader->viewCount(); ++v) benchmark::DoNotOptimize(reader->camera(v));
        const auto after = residentKB();
        heapKB = after.first - before.first;
        mappedKB = after.second - before.second;
    }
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
    state.counters["heap_KB"] = heapKB;
    state.counters["mapped_KB"] = mappedKB;
}
BENCHMARK(BM_OpenPackage)->Arg(100)->Arg(2000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
