#include "Eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "EvalReport.h"
#include "ImageInput.h"
#include "LensResample.h"
#include "ViewerGpu.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/eval/ImageMetrics.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

// Where a held-out photo may be, in order: in --photos DIR by its file name (or by its
// path in the capture, when DIR is the capture); where the bake found it; beside the package
// by its path in the capture (a capture folder moved with the package inside it). The recorded
// path is absolute in packages made by tessera-bake; a relative one is taken relative to
// the package's folder.
std::vector<fs::path> photoCandidates(const ViewerOptions& o, const renderer::TestCamera& test) {
    const fs::path packageDir = fs::path(o.package).parent_path();
    const fs::path recorded = test.image.is_absolute() ? test.image : packageDir / test.image;
    std::vector<fs::path> out;
    if (!o.photos.empty()) {
        out.push_back(fs::path(o.photos) / test.image.filename());
        if (test.inCapture != test.image.filename()) out.push_back(fs::path(o.photos) / test.inCapture);
    }
    out.push_back(recorded);
    const fs::path beside = (packageDir.empty() ? fs::path(".") : packageDir) / test.inCapture;
    if (beside.lexically_normal() != recorded.lexically_normal()) out.push_back(beside);
    return out;
}

// Every photo is found, read and checked before anything is rendered; a photo found
// nowhere is one line that says where it was looked for.
Result<std::vector<eval::Image>> readPhotos(const ViewerOptions& o, const renderer::Renderer& renderer) {
    std::vector<eval::Image> photos;
    for (const renderer::TestCamera& test : renderer.testCameras()) {
        if (test.image.empty())
            return makeError("{}: held-out view '{}' records no photo", o.package, test.name);
        const std::vector<fs::path> candidates = photoCandidates(o, test);
        const auto found = std::find_if(candidates.begin(), candidates.end(), [](const fs::path& p) {
            std::error_code ec;
            return fs::is_regular_file(p, ec);
        });
        if (found == candidates.end()) {
            std::string looked;
            for (const fs::path& p : candidates) looked += (looked.empty() ? "" : ", ") + p.string();
            return makeError("{}: the photo of held-out view '{}' is not found (looked at {}); give its folder with "
                             "--photos DIR",
                             o.package, test.name, looked);
        }
        TESSERA_TRY(eval::Image photo, readImage(*found));
        const int w = test.lens.isPinhole() ? test.camera.width() : test.photo.width;
        const int h = test.lens.isPinhole() ? test.camera.height() : test.photo.height;
        if (photo.width != w || photo.height != h)
            return makeError("{}: the held-out photo is {}x{} but its camera ('{}' in {}) is {}x{}",
                             found->string(), photo.width, photo.height, test.name, o.package, w, h);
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
    TESSERA_TRY(std::vector<eval::Image> photos, readPhotos(o, *renderer));
    std::optional<EvalReport> report;
    if (!o.report.empty()) {
        TESSERA_TRY(auto created, EvalReport::create(o.report, o.package));
        report.emplace(std::move(created));
    }

    eval::EvalResults results;
    for (renderer::RenderMode mode : renderer::kAllModes)
        results.modes.push_back(renderer::modeName(mode));
    results.device = device->info().name;
    results.width = photos.front().width;
    results.height = photos.front().height;
    // The photos taken through a lens with distortion: rendered in a pinhole frame that holds
    // all of each and resampled onto its pixels.
    std::vector<std::optional<LensResample>> lenses(tests.size());
    for (size_t t = 0; t < tests.size(); ++t) {
        if (tests[t].lens.isPinhole()) continue;
        lenses[t] = LensResample::create(tests[t]);
        if (!lenses[t])
            return makeError("{}: held-out view '{}': its lens ({}) cannot be inverted over the photo's border",
                             o.package, tests[t].name, ibr::lensModelName(tests[t].lens.model));
    }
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
        const ibr::Camera& full = lenses[t] ? lenses[t]->renderCamera() : test.camera;
        // Streaming is not what is measured: the views are resident before the clock starts.
        TESSERA_CHECK(renderer->waitForViews(full));
        // The camera rendered: the held-out one, or at --render-scale of its size.
        const int w = full.width(), h = full.height();
        const int scaledW = std::max(1, int(std::lround(w * o.renderScale)));
        const int scaledH = std::max(1, int(std::lround(h * o.renderScale)));
        const ibr::Camera camera =
            scaledW == w && scaledH == h
                ? full
                : ibr::Camera(full.intrinsics().scaled(scaledW, scaledH), full.rotation(), full.translation());
        // A render on the photo's pixels: upscaled as the window upscales a scaled frame, and
        // through the photo's lens.
        auto atPhotoSize = [&](std::vector<uint8_t> pixels) {
            eval::Image image = eval::resizeBilinear(eval::Image(scaledW, scaledH, std::move(pixels)), w, h);
            return lenses[t] ? lenses[t]->toPhoto(image) : image;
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
