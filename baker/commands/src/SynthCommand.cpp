#include <cstdio>
#include <memory>
#include <string>

#include "commands/CommandRegistry.h"
#include "synth/SynthCapture.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"

namespace tessera::baker {

Command registerSynthCommand(CLI::App& root) {
    struct Options {
        synth::SynthOptions synth;
        std::string size = "960x640";
    };
    auto options = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand(
        "synth", "Render a procedural capture with exact ground truth (images/, sparse/, gt/)");
    synth::SynthOptions& s = options->synth;
    app->add_option("--out", s.out, "Output capture folder")->required();
    app->add_option("--scene", s.scene, "Scene recipe: a name in assets/scenes/ or a .json path")
        ->capture_default_str();
    app->add_option("--views", s.views, "Number of input views")->capture_default_str();
    app->add_option("--test-views", s.testViews,
                    "Number of held-out test views (half on the path, half off it)")
        ->capture_default_str();
    app->add_option("--size", options->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    app->add_option("--seed", s.seed, "Random seed (same seed, same bytes)")->capture_default_str();
    app->add_option("--samples", s.samples, "Anti-aliasing samples per pixel")
        ->capture_default_str();
    app->add_option("--threads", s.threads, "Worker threads (0: all cores); output is the same")
        ->capture_default_str();
    app->add_option("--lens", s.lens,
                    "The lens the photos are taken through: pinhole, simple-radial, opencv (a phone's "
                    "pincushion, a barrel), or COLMAP's MODEL:COEFFICIENTS (SIMPLE_RADIAL:0.03); with "
                    "distortion the capture has no gt/depth or gt/classes")
        ->capture_default_str();
    app->add_option("--point-spacing", s.pointSpacing,
                    "Spacing of the SfM points' sampling grid, pixels of a 960-wide image (larger: "
                    "fewer points; 32 gives a real capture's ~10,000 observations per view)")
        ->capture_default_str();
    return Command{
        app, [options]() -> Status {
            synth::SynthOptions o = options->synth;
            TESSERA_CHECK(checkOutputDirectory(o.out, "--out"));
            int w = 0, h = 0;
            char tail = 0;
            if (std::sscanf(options->size.c_str(), "%dx%d%c", &w, &h, &tail) != 2)
                return makeError("synth: --size '{}': expected WIDTHxHEIGHT", options->size);
            o.width = w;
            o.height = h;
            TESSERA_TRY(synth::SynthSummary r, synth::runSynth(o));
            logInfo(
                "synth: wrote {}: {} input + {} test views, {} points ({} outliers), "
                "{} observations ({:.1f} per point), {:.1f} s, {:.1f} MB",
                o.out.string(), r.views, r.testViews, r.points, r.outliers, r.observations,
                r.points ? static_cast<double>(r.observations) / r.points : 0.0, r.seconds,
                r.outputBytes / 1e6);
            return {};
        }};
}

}  // namespace tessera::baker
