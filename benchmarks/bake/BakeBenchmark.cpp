// bench_bake: the whole bake on a capture, timed per stage, with peak memory. By default it
// renders the default synthetic capture (12 views, 960x640) once into the build folder and
// bakes it; --capture bakes another (e.g. ../shared/datasets/herzjesu25) at its native size.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sys/resource.h>

#include <filesystem>

#include "bake/Bake.h"
#include "synth/SynthCapture.h"
#include "tessera/core/Log.h"

namespace fs = std::filesystem;
using namespace tessera;

int main(int argc, char** argv) {
    CLI::App app{"Times the whole bake per stage (a benchmark, not a test)"};
    std::string capture;
    std::string out = "bench-bake.tpk";
    std::string holdout = "none";
    int maxSize = 0;
    app.add_option("--capture", capture, "Capture folder (default: the synthetic street, made once)");
    app.add_option("--out", out, "Package to write")->capture_default_str();
    app.add_option("--holdout", holdout, "none, every8 or names")->capture_default_str();
    app.add_option("--max-size", maxSize, "Downscale (0: native size)")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    if (capture.empty()) {
        capture = "bench-synthetic";
        if (!fs::exists(fs::path(capture) / "sparse")) {
            synth::SynthOptions options;
            options.out = capture;
            auto made = synth::runSynth(options);
            if (!made) {
                logError("{}", made.error().message);
                return 1;
            }
        }
    }
    baker::BakeOptions options;
    options.import.holdout = holdout;
    options.import.maxSize = maxSize;
    auto report = baker::bakeCapture(capture, out, options);
    if (!report) {
        logError("{}", report.error().message);
        return 1;
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    fmt::print("bake of {}: {} views, {:.2f} MP, package {:.1f} MB\n", capture, report->views,
               report->megapixels, report->packageBytes / 1e6);
    fmt::print("{}", baker::formatStageTimes(*report));
    fmt::print("peak memory: {:.0f} MB\n", usage.ru_maxrss / 1024.0);
    fmt::print("{}", baker::formatLabelTable(report->labelCounts));
    return 0;
}
