#pragma once
// tessera-view's command line: what to open, how, and where the output goes.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "tessera/core/Result.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/shell/SharedFlags.h"

namespace tessera::app {

struct ViewerOptions {
    std::string package;
    std::string mode = "selective";
    uint64_t gpuBudgetMb = 1024;
    uint64_t hostBudgetMb = 2048;
    // --device, --validation, --target-fps, --no-dynamic-resolution. Headless frames and eval
    // render at exactly the size asked; bench times the dynamic resolution at --target-fps.
    shell::SharedFlags shared;
    // Headless.
    bool headless = false;
    std::string path;  // a JSON file, "default" or "free"; empty: default
    std::string out;
    std::string size;  // "WxH"; empty: the view's size (headless) or 1280x720 (window)
    double fps = 30;
    int64_t maxFrames = 20000;  // --max-frames: a longer path is refused, not rendered for days
    std::string video;
    std::string cameraOf;
    bool labelTint = false;
    bool noFill = false;  // --no-fill: holes stay alpha 0 (headless frames, window)
    int layers = 0;       // --layers: input views drawn per frame, 0 = auto (RendererOptions::viewsPerFrame)
    double coverageWeight = 1.0;  // --coverage-weight (RendererOptions::coverageWeight)
    int blendViews = 0;   // --blend-views: views blended per pixel (0: RenderSettings::blendViews)
    // --cpu-warp / --device-warp: where the SWARP solve runs (RenderSettings::warpSolve);
    // neither: on the device when it is a GPU, on the CPU under lavapipe.
    bool cpuWarp = false;
    bool deviceWarp = false;
    renderer::WarpSolve warpSolve() const {
        return cpuWarp ? renderer::WarpSolve::Cpu : deviceWarp ? renderer::WarpSolve::Device : renderer::WarpSolve::Auto;
    }
    bool noConfidence = false;  // --no-confidence (RenderSettings::confidenceWeights off)
    bool noConfidenceFill = false;  // --no-confidence-fill (RenderSettings::confidenceFill off)
    bool noAgreementFill = false;   // --no-agreement-fill (RenderSettings::agreementFill off)
    bool noLoneViewFill = false;    // --no-lone-view-fill (RenderSettings::loneViewFill off)
    bool noExposure = false;        // --no-exposure (RenderSettings::exposureAgreement off)
    bool noVisibilityTest = false;  // --no-visibility-test (RenderSettings::visibilityTest off)
    bool noSeamFill = false;  // --no-seam-fill (RenderSettings::seamFill off)
    bool bilinear = false;    // --bilinear (RenderSettings::bicubic off)
    // The blend and solve settings every render of this run shares (--blend-views,
    // --no-confidence, --no-confidence-fill, --no-agreement-fill, --no-exposure, --no-lone-view-fill,
    // --no-visibility-test, --no-seam-fill, --bilinear, --cpu-warp / --device-warp); mode,
    // tint and fill are each caller's.
    renderer::RenderSettings renderSettings() const {
        renderer::RenderSettings s;
        if (blendViews > 0) s.blendViews = blendViews;
        s.confidenceWeights = !noConfidence;
        s.confidenceFill = !noConfidenceFill;
        s.agreementFill = !noAgreementFill;
        s.loneViewFill = !noLoneViewFill;
        s.exposureAgreement = !noExposure;
        s.visibilityTest = !noVisibilityTest;
        s.seamFill = !noSeamFill;
        s.bicubic = !bilinear;
        s.warpSolve = warpSolve();
        return s;
    }
    bool panel = false;  // --panel: the debug panel over headless frames
    bool bench = false;  // --bench: FPS and time per pass of every mode
    int benchFrames = 60;  // --frames (alias --bench-frames)
    std::string plot;      // --plot: the bench's box plot PNG (default: beside --json)
    // Evaluation.
    bool eval = false;   // --eval: every held-out camera in every mode against its photo
    std::string json;    // --json: the numbers of --eval or --bench for scripts
    std::string report;  // --report DIR: image sheets, a PSNR plot and index.html (--eval)
    std::string photos;  // --photos DIR: where --eval finds the held-out photos, by name
    // --render-scale: --eval renders at this fraction of each photo's size and upscales
    // bilinearly, as the window's dynamic resolution does (1: exactly the photo's size).
    double renderScale = 1.0;
    // Windowed.
    std::string screenshot;
    int screenshotFrames = 5;
    bool quiet = false;
};

// Adds every option to `app`, bound to `options`.
void addViewerOptions(CLI::App& app, ViewerOptions& options);

// Checks combinations the parser cannot (e.g. --headless needs --out).
Status validateOptions(const ViewerOptions& options);
// The output paths (--out, --video, --json, --plot, --report, --screenshot) can be written:
// checked before the package is opened, so that a bad path fails at once.
Status checkOutputs(const ViewerOptions& options);

}  // namespace tessera::app
