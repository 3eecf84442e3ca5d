// A typical superpixel: 20 x 20 px, 10 px cells (9 vertices, 8 triangles), 15 samples.
#include "tessera/ibr/Warp.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace tessera::ibr;

namespace {

struct Superpixel {
    WarpMesh mesh;
    std::vector<Eigen::Vector2d> sources, targets;
};

Superpixel makeSuperpixel(int size, double cell, int samples) {
    Superpixel s;
    s.mesh = *buildWarpMesh([](int, int) { return true; }, 100, 100, 100 + size - 1, 100 + size - 1,
                            cell);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(100.5, 100 + size - 0.5);
    for (int k = 0; k < samples; ++k) {
        s.sources.emplace_back(u(rng), u(rng));
        s.targets.push_back(s.sources.back() * 1.05 + Eigen::Vector2d(4, -2));
    }
    return s;
}

void args(benchmark::internal::Benchmark* b) {
    b->Args({20, 10, 15})->Args({40, 10, 40})->Args({60, 15, 60});
}

void BM_WarpFactor(benchmark::State& state) {
    const auto s = makeSuperpixel(int(state.range(0)), double(state.range(1)), int(state.range(2)));
    for (auto _ : state) {
        auto sys = WarpSystem::build(s.mesh, s.sources);
        benchmark::DoNotOptimize(sys);
    }
    state.counters["vertices"] = double(s.mesh.vertices.size());
}
BENCHMARK(BM_WarpFactor)->Apply(args);

void BM_WarpSolve(benchmark::State& state) {
    const auto s = makeSuperpixel(int(state.range(0)), double(state.range(1)), int(state.range(2)));
    const auto sys = WarpSystem::build(s.mesh, s.sources);
    for (auto _ : state) {
        auto v = sys->solve(s.targets);
        benchmark::DoNotOptimize(v);
    }
}
BENCHMARK(BM_WarpSolve)->Apply(args);

void BM_WarpDenseMatVec(benchmark::State& state) {
    const auto s = makeSuperpixel(int(state.range(0)), double(state.range(1)), int(state.range(2)));
    const auto sys = WarpSystem::build(s.mesh, s.sources);
    const Eigen::MatrixXd m = sys->denseOperator();
    const Eigen::VectorXd c = sys->denseOffset();
    Eigen::VectorXd p(2 * Eigen::Index(s.targets.size()));
    for (std::size_t k = 0; k < s.targets.size(); ++k)
        p.segment<2>(2 * Eigen::Index(k)) = s.targets[k];
    Eigen::VectorXd out(m.rows());
    for (auto _ : state) {
        out.noalias() = m * p;
        out += c;
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_WarpDenseMatVec)->Apply(args);

}  // namespace

BENCHMARK_MAIN();
