// bench_densify: seconds per megapixel-image of `tessera-bake densify` (its target and
// what it measured: docs/results.md), with the point counts and, on the synthetic
// capture, the depth accuracy. By default it renders the default synthetic capture (12
// views, 960x640) once into the build folder; --capture densifies another into a scratch PLY
// (the capture itself is not written to).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sys/resource.h>

#include <filesystem>

#include "densify/Densify.h"
#include "synth/SynthCapture.h"
#include "tessera/core/Log.h"

namespace fs = std::filesystem;
using namespace tessera;

int main(int argc, char** argv) {
    CLI::App app{"Times tessera-bake densify (a benchmark, not a test)"};
    densify::DensifyOptions options;
    std::string capture;
    options.out = "bench-densify/points.ply";
    app.add_option("--capture", capture, "Capture folder (default: the synthetic street, made once)");
    app.add_option("--max-size", options.maxSize, "Working resolution (long side; 0: full)")
        ->capture_default_str();
    app.add_option("--holdout", options.holdout, "none, every8 or names")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    if (capture.empty()) {
        capture = "bench-synthetic";
        if (!fs::exists(fs::path(capture) / "sparse")) {
            synth::SynthOptions synth;
            synth.out = capture;
            auto made = synth::runSynth(synth);
            if (!made) {
                logError("{}", made.error().message);
                return 1;
            }
        }
    }
    options.capture = capture;
    auto s = densify::runDensify(options);
    if (!s) {
        logError("{}", s.error().message);
        return 1;
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    fmt::print("densify of {}: {} views, {:.2f} MP (working long side {})\n", capture, s->views,
               s->megapixels, options.maxSize);
    fmt::print("time: {:.1f} s total, {:.1f} s plane sweep; {:.2f} s per megapixel-image\n",
               s->seconds, s->sweepSeconds, s->seconds / s->megapixels);
    fmt::print("points: {} sparse ({} observations in these views) -> {} dense ({} observations, "
               "{:.1f}x); median reprojection error {:.3f} px\n",
               s->sparsePoints, s->sparseObservations, s->densePoints, s->denseObservations,
               static_cast<double>(s->denseObservations) / std::max<size_t>(1, s->sparseObservations),
               s->medianReprojectionError);
    if (s->filteredAccuracy)
        fmt::print("ground truth: median relative depth error {:.4f} ({:.4f} before filtering), "
                   "completeness {:.1f} % ({:.1f} % before)\n",
                   s->filteredAccuracy->medianRelativeError, s->rawAccuracy->medianRelativeError,
                   100 * s->filteredAccuracy->completeness, 100 * s->rawAccuracy->completeness);
    fmt::print("peak memory: {:.0f} MB\n", usage.ru_maxrss / 1024.0);
    return 0;
}
