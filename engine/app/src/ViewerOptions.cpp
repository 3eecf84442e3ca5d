#include "ViewerOptions.h"

#include <charconv>

#include "tessera/core/FileIO.h"
#include "tessera/ibr/LayerCount.h"
#include "tessera/shell/SizeOption.h"

namespace tessera::app {

void addViewerOptions(CLI::App& app, ViewerOptions& o) {
    app.add_option("package", o.package, "Scene package (.tpk) made by tessera-bake")->required();
    app.add_option("--mode", o.mode, "Rendering mode: selective (the baked labels), fplan, plan, swarp, mesh (the depth grids, FPLAN without one)")
        ->check(CLI::IsMember({"selective", "fplan", "plan", "swarp", "mesh"}))
        ->capture_default_str();
    app.add_option("--gpu-budget", o.gpuBudgetMb, "GPU memory budget for resident views, in MiB (LRU eviction)")
        ->capture_default_str();
    app.add_option("--host-budget", o.hostBudgetMb,
                   "Host memory budget for decoded views, in MiB (LRU: views drawn or resident on the GPU stay)")
        ->capture_default_str();
    shell::addSharedFlags(app, o.shared);
    app.add_flag("--tint", o.labelTint, "Tint pixels by the label of their superpixel (FPLAN dark red, PLAN red, SWARP blue)");
    app.add_flag("--no-fill", o.noFill,
                 "Leave the holes (pixels no input view covers) unfilled: black with alpha 0 in the PNG frames, "
                 "so that other tools can score only the covered pixels");

    app.add_flag("--cpu-warp", o.cpuWarp,
                 "Solve the SWARP warps on the CPU worker threads, the reference path (every mode, --eval and "
                 "--bench included); default: on the device when it is a GPU, on the CPU when the Vulkan "
                 "device is the CPU itself (lavapipe, where the shader solve is slower)");
    app.add_flag("--device-warp", o.deviceWarp,
                 "Solve the SWARP warps in one compute dispatch per layer even on a CPU device (lavapipe)");
    app.add_option("--blend-views", o.blendViews,
                   fmt::format("Views blended per pixel: of the frame's layers that show the pixel's surface, "
                               "the best by ULR penalty (every mode, --eval and --bench included) [{}, at most "
                               "the layers drawn]",
                               renderer::RenderSettings{}.blendViews))
        ->check(CLI::Range(1, 8));
    app.add_option("--coverage-weight", o.coverageWeight,
                   "How much what a view adds to the image's coverage counts against its distance when the "
                   "frame's views are chosen out of the 3 x --layers nearest: covering the whole image once "
                   "is worth this many median camera spacings (or radians of turn); 0: the nearest views only")
        ->check(CLI::Range(0.0, 100.0))
        ->capture_default_str();
    app.add_flag("--no-confidence", o.noConfidence,
                 "Blend the views by ULR penalty alone, not also by how well each superpixel's surface "
                 "explained the other photos at bake time (its photo-consistency; every mode, --eval and "
                 "--bench included)");
    app.add_flag("--no-confidence-fill", o.noConfidenceFill,
                 "Draw a pixel that only photo-inconsistent fragments cover as it is, not faded into the "
                 "hole fill by its confidence (every mode, --eval and --bench included; --no-confidence "
                 "implies it)");
    app.add_flag("--no-agreement-fill", o.noAgreementFill,
                 "Draw a pixel whose blended views disagree on its colour as their mix, not faded into the "
                 "hole fill (every mode, --eval and --bench included)");
    app.add_flag("--no-exposure", o.noExposure,
                 "Compare the blended views' colours as the photos have them, not with each photo's "
                 "exposure (estimated at bake time from the tracks) divided out, when deciding whether "
                 "they agree (every mode, --eval and --bench included)");
    app.add_flag("--no-lone-view-fill", o.noLoneViewFill,
                 "Draw a pixel whose surface only one of the frame's views draws as that view has it, not "
                 "faded into the hole fill (every mode, --eval and --bench included)");
    app.add_flag("--no-visibility-test", o.noVisibilityTest,
                 "Where the views disagree on a pixel's surface, do not leave out the fragments that two "
                 "other views see past (empty space by their depth; every mode, --eval and --bench "
                 "included)");
    app.add_flag("--no-seam-fill", o.noSeamFill,
                 "Leave the cracks that open between a view's neighbouring superpixels in the novel view: "
                 "do not let each superpixel also draw its neighbours' pixels next to its outline (up to "
                 "2 pixels) at its own surface (every mode, --eval and --bench included)");
    app.add_flag("--bilinear", o.bilinear,
                 "Sample the input photos bilinearly, one texture tap per layer fragment, instead of "
                 "through the bicubic (9 taps; sharper layers: bilinear interpolation averages the texels "
                 "it falls between; every mode, --eval and --bench included)");
    app.add_option("--layers", o.layers,
                   fmt::format("Input views drawn per frame (1 to 8), each into its own layer: near ones by "
                               "distance and angle (ibr::selectViews) that together cover the image "
                               "(--coverage-weight); more layers cover more and blend more views, at a frame "
                               "cost about proportional. auto (the default): {} where the capture's cameras "
                               "look the same way (a street), {} where they turn around the scene (over {:g} "
                               "degrees between neighbouring views)",
                               ibr::kLayersWhereAxesAreParallel, ibr::kLayersWhereCamerasTurn,
                               ibr::kTurningCaptureDegrees))
        ->transform(CLI::Validator(
            [](std::string& value) -> std::string {
                if (value == "auto") {
                    value = "0";
                    return {};
                }
                int n = 0;
                const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), n);
                if (error != std::errc() || end != value.data() + value.size() || n < 1 || n > 8)
                    return "'" + value + "' is neither a layer count from 1 to 8 nor auto";
                return {};
            },
            "N|auto"))
        ->option_text("N|auto");

    const char* headless = "Headless";
    app.add_flag("--headless", o.headless, "Render without a window: numbered PNG frames into --out")->group(headless);
    app.add_option("--path", o.path,
                   "Camera path: a JSON file (docs/camera-paths.md), 'default' (through the input views) or "
                   "'free' (leaves the input path sideways); default: 'default'")
        ->group(headless);
    app.add_option("--out", o.out, "Output folder for frame_0000.png ... (headless)")->group(headless);
    app.add_flag("--panel", o.panel,
                 "Draw the debug panel over the headless frames (never there unless asked)")
        ->group(headless);
    app.add_option("--size", o.size,
                   "Output size WxH (headless default: the first input view's size; window default: 1280x720)")
        ->group(headless);
    app.add_option("--fps", o.fps, "Frames per second of path time (headless)")
        ->check(CLI::Range(0.01, 1000.0))
        ->capture_default_str()
        ->group(headless);
    app.add_option("--max-frames", o.maxFrames,
                   "Refuse a path that gives more frames than this at --fps (headless)")
        ->check(CLI::Range(int64_t{1}, int64_t{1} << 40))
        ->capture_default_str()
        ->group(headless);
    app.add_option("--video", o.video, "Also encode the frames as an MP4 (H.264, needs ffmpeg)")->group(headless);
    app.add_option("--camera-of", o.cameraOf,
                   "Render exactly the camera of the input or held-out view NAME (one frame, its size unless --size)")
        ->group(headless);

    const char* measure = "Evaluation and benchmark";
    app.add_flag("--eval", o.eval,
                 "Render every held-out camera of the package in every mode at its camera's size (its photo must "
                 "have that size) and compare with the photo: PSNR, SSIM and covered / hole-filled fraction per view and "
                 "mode, their means, the median frame time")
        ->group(measure);
    app.add_option("--report", o.report,
                   "With --eval: write per view an image sheet (photo, each mode, label tint, error heat map), "
                   "a PSNR plot and index.html into DIR, and every render at full size, "
                   "DIR/full/MODE/VIEW.png and unfilled (alpha 0 at holes) DIR/full/MODE/VIEW_nofill.png")
        ->option_text("DIR")
        ->group(measure);
    app.add_option("--render-scale", o.renderScale,
                   "With --eval: render each held-out view at this fraction of its size and upscale it bilinearly "
                   "to the photo's size before scoring, as the window does under dynamic resolution: the quality "
                   "a scale costs")
        ->check(CLI::Range(0.05, 1.0))
        ->capture_default_str()
        ->group(measure);
    app.add_flag("--bench", o.bench,
                 "Time every mode along the default walkthrough, modes interleaved frame by frame after a "
                 "warm-up: median and p90 frame time, time per pass, selective/swarp and selective/fplan "
                 "(--size, default 1280x720)")
        ->group(measure);
    app.add_option("--frames,--bench-frames", o.benchFrames, "Timed frames per mode for --bench")
        ->check(CLI::Range(3, 100000))
        ->capture_default_str()
        ->group(measure);
    app.add_option("--photos", o.photos,
                   "With --eval: the folder of the held-out photos (by their names), when the capture the "
                   "package was baked from has moved (default: where the bake found them, else beside the "
                   "package as in the capture)")
        ->option_text("DIR")
        ->group(measure);
    app.add_option("--json", o.json, "Write the numbers of --eval or --bench to this JSON file (for scripts)")
        ->option_text("FILE")
        ->group(measure);
    app.add_option("--plot", o.plot,
                   "With --bench: the PNG box plot of the frame times (default: the --json path with .png)")
        ->option_text("FILE")
        ->group(measure);
    const char* window = "Window";
    app.add_option("--screenshot", o.screenshot,
                   "Open the window, render a few frames with the debug panel, save the last as PNG, exit")
        ->group(window);
    app.add_option("--screenshot-frames", o.screenshotFrames, "Frames rendered before the screenshot")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str()
        ->group(window);
    app.add_flag("-q,--quiet", o.quiet, "Only print errors");
}

Status validateOptions(const ViewerOptions& o) {
    if (!o.report.empty() && !o.eval) return makeError("--report DIR goes with --eval");
    if (!o.json.empty() && !o.eval && !o.bench) return makeError("--json FILE goes with --eval or --bench");
    if (!o.plot.empty() && !o.bench) return makeError("--plot FILE goes with --bench");
    if (o.renderScale != 1.0 && !o.eval) return makeError("--render-scale goes with --eval");
    if (o.cpuWarp && o.deviceWarp) return makeError("use either --cpu-warp or --device-warp, not both");
    if (o.layers > 0 && o.blendViews > o.layers)
        return makeError("--blend-views {} is more than the {} layers drawn: raise --layers or lower --blend-views",
                         o.blendViews, o.layers);
    if (o.eval) {
        if (o.bench) return makeError("use either --eval or --bench, not both");
        if (o.headless || !o.out.empty() || !o.screenshot.empty() || !o.video.empty() || !o.cameraOf.empty() ||
            !o.path.empty())
            return makeError("--eval renders the held-out cameras on its own: drop --headless, --out, --path, "
                             "--video, --camera-of and --screenshot");
        if (!o.size.empty()) return makeError("--eval renders each held-out camera at its photo's size: drop --size");
        if (o.noFill)
            return makeError("--eval scores the hole-filled renders: drop --no-fill (--report DIR also writes "
                             "each render unfilled, DIR/full/MODE/VIEW_nofill.png)");
        return {};
    }
    if (o.bench) {
        if (o.headless || !o.out.empty() || !o.screenshot.empty())
            return makeError("--bench renders on its own: drop --headless, --out and --screenshot");
        if (o.noFill) return makeError("--bench times the whole frame, hole fill included: drop --no-fill");
        if (!o.size.empty()) TESSERA_CHECK(shell::parseSize(o.size));
        return {};
    }
    if (o.headless && o.out.empty()) return makeError("--headless needs --out DIR");
    if (!o.headless && (!o.out.empty() || !o.video.empty() || !o.cameraOf.empty() || !o.path.empty()))
        return makeError("--out, --path, --video and --camera-of need --headless");
    if (o.headless && !o.screenshot.empty()) return makeError("--screenshot opens a window: drop --headless");
    if (!o.cameraOf.empty() && !o.path.empty()) return makeError("use either --camera-of or --path, not both");
    if (!o.size.empty()) TESSERA_CHECK(shell::parseSize(o.size));
    return {};
}

Status checkOutputs(const ViewerOptions& o) {
    if (!o.out.empty()) TESSERA_CHECK(checkOutputDirectory(o.out, "--out"));
    if (!o.report.empty()) TESSERA_CHECK(checkOutputDirectory(o.report, "--report"));
    if (!o.video.empty()) TESSERA_CHECK(checkOutputFile(o.video, "--video"));
    if (!o.json.empty()) TESSERA_CHECK(checkOutputFile(o.json, "--json"));
    if (!o.plot.empty()) TESSERA_CHECK(checkOutputFile(o.plot, "--plot"));
    if (!o.screenshot.empty()) TESSERA_CHECK(checkOutputFile(o.screenshot, "--screenshot"));
    return {};
}

}  // namespace tessera::app
