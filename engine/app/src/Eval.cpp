#include "Eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "EvalReport.h"
#include "ImageInput.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/eval/ImageMetrics.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

// The photo recorded for a held-out camera: absolute in packages made by tessera-bake; a
// relative one is taken relative to the package's folder.
fs::path photoPath(const std::string& package, const renderer::TestCamera& test) {
    if (test.image.empty() || test.image.is_absolute()) return test.image;
    return fs::path(package).parent_path() / test.image;
}

// Every photo is read and checked before anything is rendered.
Result<std::vector<eval::Image>> readPhotos(const std::string& package,
                                            const renderer::Renderer& renderer) {
    std::vector<eval::Image> photos;
    for (const renderer::TestCamera& test : renderer.testCameras()) {
        const fs::path path = photoPath(package, test);
        if (path.empty())
            return makeError("{}: held-out view '{}' records no photo", package, test.name);
        TESSERA_TRY(eval::Image photo, readImage(path));
        if (photo.width != test.camera.width() || photo.height != test.camera.height())
            return makeError("{}: the held-out photo is {}x{} but its camera ('{}' in {}) is {}x{}",
                             path.string(), photo.width, photo.height, test.name, package,
                             test.camera.width(), test.camera.height());
        photos.push_back(std::move(photo));
    }
    return photos;
}

}  // namespace

Status runEval(const ViewerOptions& o, const RendererFactory& factory) {
    TESSERA_TRY(HeadlessGpu gpu, HeadlessGpu::open(o, factory));
    const std::unique_ptr<vk::Device>& device = gpu.device;
    const std::unique_ptr<renderer::Renderer>& renderer = gpu.renderer;
    const auto& tests = renderer->testCameras();
    if (tests.empty())
        return makeError(
            "{}: the package records no held-out cameras (bake a synthetic capture, or a real one "
            "with --holdout)",
            o.package);
    TESSERA_TRY(std::vector<eval::Image> photos, readPhotos(o.package, *renderer));
    std::optional<EvalReport> report;
    if (!o.report.empty()) {
        TESSERA_TRY(auto created, EvalReport::create(o.report, o.package));
        report.emplace(std::move(created));
    }

    eval::EvalResults results;
    for (renderer::RenderMode mode : renderer::kAllModes)
        results.modes.push_back(renderer::modeName(mode));
    results.device = device->info().name;
    results.width = tests.front().camera.width();
    results.height = tests.front().camera.height();
    results.renderScale = o.renderScale;
    logInfo("{}: {} held-out view(s), {} modes, on {}{}", o.package, tests.size(),
            results.modes.size(), results.device,
            o.renderScale != 1.0
                ? fmt::format(", rendered at {:g} % of each photo's size and upscaled", 100 * o.renderScale)
                : std::string());

    // One untimed render first: the output targets and the first use of the pipelines are
    // not part of any mode's frame time.
    TESSERA_CHECK(renderer->renderToPixels(tests.front().camera, {}));
    Progress progress("eval", tests.size() * renderer::kAllModes.size(), "renders");
    for (size_t t = 0; t < tests.size(); ++t) {
        const renderer::TestCamera& test = tests[t];
        eval::EvalResults::View view{test.name, {}, {}, {}, {}};
        ViewImages images;
        // Streaming is not what is measured: the views are resident before the clock starts.
        TESSERA_CHECK(renderer->waitForViews(test.camera));
        // The camera rendered: the held-out one, or at --render-scale of its size.
        const int w = test.camera.width(), h = test.camera.height();
        const int scaledW = std::max(1, int(std::lround(w * o.renderScale)));
        const int scaledH = std::max(1, int(std::lround(h * o.renderScale)));
        const ibr::Camera camera =
            scaledW == w && scaledH == h
                ? test.camera
                : ibr::Camera(test.camera.intrinsics().scaled(scaledW, scaledH),
                              test.camera.rotation(), test.camera.translation());
        // A render at the photo's size: upscaled as the window upscales a scaled frame.
        auto atPhotoSize = [&](std::vector<uint8_t> pixels) {
            return eval::resizeBilinear(eval::Image(scaledW, scaledH, std::move(pixels)), w, h);
        };
        for (renderer::RenderMode mode : renderer::kAllModes) {
            renderer::RenderSettings settings = o.renderSettings();
            settings.mode = mode;
            const auto start = std::chrono::steady_clock::now();
            TESSERA_TRY(std::vector<uint8_t> pixels, renderer->renderToPixels(camera, settings));
            view.frameMs.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
            view.holes.push_back(renderer->lastStats().holeFraction);
            const eval::Image render = atPhotoSize(std::move(pixels));
            TESSERA_TRY(double p, eval::psnr(render, photos[t]));
            TESSERA_TRY(double s, eval::ssim(render, photos[t]));
            view.psnr.push_back(p);
            view.ssim.push_back(s);
            if (report) {
                // The same render without the fill (untimed), for scoring on covered pixels.
                settings.fillHoles = false;
                TESSERA_TRY(std::vector<uint8_t> raw, renderer->renderToPixels(camera, settings));
                images.unfilled.push_back(atPhotoSize(std::move(raw)));
                images.renders.push_back(render);
            }
            progress.advance();
        }
        results.views.push_back(std::move(view));
        if (report) {
            renderer::RenderSettings tint = o.renderSettings();
            tint.labelTint = true;
            TESSERA_TRY(std::vector<uint8_t> pixels, renderer->renderToPixels(camera, tint));
            images.tinted = atPhotoSize(std::move(pixels));
            images.photo = std::move(photos[t]);
            TESSERA_CHECK(report->addView(results, t, images));
        }
    }
    progress.finish();
    std::string table = eval::evalTable(results);
    table.pop_back();  // logInfo ends the line
    logInfo("{}", table);
    if (!o.json.empty()) {
        TESSERA_CHECK(writeTextFileAtomic(o.json, eval::evalJson(results).dump(2) + "\n"));
        logInfo("wrote {}", o.json);
    }
    if (report) {
        TESSERA_CHECK(report->finish(results));
        logInfo("wrote the report to {}", (report->dir() / "index.html").string());
    }
    return gpu.close();
}

}  // namespace tessera::app
