// View selection at scale: the renderer picks the views for a frame among every view of the
// package, twice a frame (prefetch and draw). Side by side on the same street of 100, 2000 and 10,000 cameras: the scan (ibr::selectViews) and
// the k-d tree (ibr::ViewIndex), per query; and what opening a package costs for the camera
// spacing, the scan's O(n^2) against the tree's O(n log n), plus building the tree.
#include <benchmark/benchmark.h>

#include <random>

#include "tessera/ibr/ViewIndex.h"

using namespace tessera::ibr;

namespace {

// A street walked at 0.5 m per photo, cameras jittered and turned a little, as a phone
// video's frames.
std::vector<ViewPose> street(int n) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<ViewPose> views;
    for (int i = 0; i < n; ++i)
        views.push_back({Eigen::Vector3d(0.5 * i, 0.2 * u(rng), 0.1 * u(rng)),
                         Eigen::Vector3d(0.3 * u(rng), 0.1 * u(rng), 1).normalized()});
    return views;
}

// Novel cameras along the same street, between and beside the photos.
std::vector<ViewPose> walk(int n) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> along(0, 0.5 * n), u(-1, 1);
    std::vector<ViewPose> out;
    for (int i = 0; i < 256; ++i)
        out.push_back({Eigen::Vector3d(along(rng), u(rng), 0.3 * u(rng)),
                       Eigen::Vector3d(0.3 * u(rng), 0.1 * u(rng), 1).normalized()});
    return out;
}

ViewSelectionOptions frameOptions() {
    ViewSelectionOptions o;
    o.count = 6;  // the frame's 4 and the prefetch's 2 more
    o.distanceScale = 0.5;
    return o;
}

void BM_SelectScan(benchmark::State& state) {
    const auto views = street(int(state.range(0)));
    const auto novel = walk(int(state.range(0)));
    size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(selectViews(novel[i++ % novel.size()], views, frameOptions()));
    state.counters["views"] = double(state.range(0));
}

void BM_SelectIndex(benchmark::State& state) {
    const auto views = street(int(state.range(0)));
    const auto novel = walk(int(state.range(0)));
    const ViewIndex index(views);
    size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(index.select(novel[i++ % novel.size()], frameOptions()));
    state.counters["views"] = double(state.range(0));
}

void BM_SpacingScan(benchmark::State& state) {
    const auto views = street(int(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(medianCameraSpacing(views));
}

void BM_BuildIndexAndSpacing(benchmark::State& state) {
    const auto views = street(int(state.range(0)));
    for (auto _ : state) {
        const ViewIndex index(views);
        benchmark::DoNotOptimize(index.medianSpacing());
    }
}

BENCHMARK(BM_SelectScan)->Arg(100)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelectIndex)->Arg(100)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpacingScan)->Arg(100)->Arg(2000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildIndexAndSpacing)->Arg(100)->Arg(2000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
