#include "synth/SynthCapture.h"

#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <system_error>

#include "SynthCameras.h"
#include "SynthLens.h"
#include "SynthModelWriter.h"
#include "SynthPoints.h"
#include "colmap/ColmapModel.h"
#include "synth/RepeatedScene.h"
#include "synth/SynthOutput.h"
#include "synth/SynthRender.h"
#include "synth/SynthScene.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::synth {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxFixedSceneViews = 1000;
constexpr int kMaxRepeatedViews = 100000;

Status checkOptions(const SynthOptions& o) {
    if (o.out.empty()) return makeError("synth: --out is required");
    if (o.views < 2 || o.views > kMaxRepeatedViews)
        return makeError("synth: --views must be in [2, {}]", kMaxRepeatedViews);
    if (o.testViews < 0 || o.testViews > 1000)
        return makeError("synth: --test-views must be in [0, 1000]");
    if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        return makeError("synth: --size must be between 16x16 and 8192x8192");
    if (o.samples < 1 || o.samples > 256) return makeError("synth: --samples must be in [1, 256]");
    if (o.threads < 0) return makeError("synth: --threads must be >= 0");
    if (!(o.pointSpacing >= 1 && o.pointSpacing <= 256))
        return makeError("synth: --point-spacing must be in [1, 256]");
    return {};
}

Status makeDirs(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot create the folder: {}", dir.string(), ec.message());
    return {};
}

colmap::Model camerasModel(const std::vector<SynthView>& views, const ibr::Intrinsics& k, const ibr::Lens& lens) {
    colmap::Model model;
    const colmap::Camera cam = lensCamera(1, k, lens);
    model.cameras.emplace(cam.id, cam);
    for (size_t i = 0; i < views.size(); ++i) {
        colmap::Image image;
        image.id = static_cast<uint32_t>(i + 1);
        image.cameraId = cam.id;
        image.name = views[i].name;
        image.rotation = views[i].camera.quaternion();
        image.translation = views[i].camera.translation();
        model.images.emplace(image.id, std::move(image));
    }
    return model;
}

std::string stem(const std::string& name) {
    return fs::path(name).stem().string();
}

nlohmann::json viewsJson(const std::vector<SynthView>& views) {
    nlohmann::json list = nlohmann::json::array();
    for (const SynthView& v : views) {
        const Eigen::Vector3d c = v.camera.centre();
        list.push_back({{"name", v.name}, {"onPath", v.onPath}, {"centre", {c.x(), c.y(), c.z()}}});
    }
    return list;
}

// Reuses an earlier synth output (its old views must not linger: a capture with fewer views
// would otherwise keep stale images); refuses any other non-empty folder.
Status prepareOutput(const fs::path& out) {
    std::error_code ec;
    if (!fs::exists(out, ec)) return {};
    if (!fs::is_directory(out, ec))
        return makeError("{}: exists and is not a folder", out.string());
    if (fs::is_empty(out, ec)) return {};
    if (!fs::exists(out / "capture.json", ec))
        return makeError(
            "{}: folder is not empty and holds no synthetic capture; refusing to "
            "overwrite it",
            out.string());
    for (const char* sub : {"images", "sparse", "gt"}) {
        fs::remove_all(out / sub, ec);
        if (ec)
            return makeError("{}: cannot remove the old output: {}", (out / sub).string(),
                             ec.message());
    }
    return {};
}

uint64_t folderBytes(const fs::path& dir) {
    uint64_t total = 0;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec)) total += it->file_size(ec);
    return total;
}

// Renders one view and writes its images: the colour image (to `photoDir`), the depth
// and the classes (to gt/). Through a lens, only the photo: the ground-truth maps are the
// undistorted views' pixel for pixel, which a distorted photo's are not.
Result<ViewRender> renderAndWrite(const SynthScene& scene, const SynthView& view,
                                  const fs::path& photoDir, const fs::path& gt, int samples) {
    ViewRender render = renderView(scene, view.camera, samples, view.lens);
    TESSERA_CHECK(writeColourPng(photoDir / view.name, render));
    if (!view.lens.isPinhole()) return render;
    TESSERA_CHECK(writeDepthTiff(gt / "depth" / (stem(view.name) + ".tiff"), render));
    TESSERA_CHECK(writeClassPng(gt / "classes" / (stem(view.name) + ".png"), render));
    return render;
}

// The input views, a batch at a time: a batch's views are rendered (each in parallel over
// its rows), their point candidates sampled (in parallel over the batch's grid rows, each
// view from its own render) and merged in view order, and the renders dropped. So what is
// held does not grow with the views: one batch's renders and candidates, and the writer's
// record per image. A batch of a few views per thread keeps the threads busy; the bytes do
// not depend on it.
Result<PointCloudStats> writeInputViews(const SynthScene& scene,
                                        const std::vector<SynthView>& inputs,
                                        const ibr::Intrinsics& k, const SynthOptions& o,
                                        Progress& progress) {
    const fs::path gt = o.out / "gt";
    TESSERA_TRY(
        SynthModelWriter writer,
        SynthModelWriter::create(camerasModel(inputs, k, inputs.front().lens), o.out / "sparse", gt / "outliers.txt"));
    PointCloudOptions points;
    points.gridSpacingPx = o.pointSpacing;
    const size_t threads =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    const size_t batch = 2 * std::max<size_t>(1, threads);
    for (size_t first = 0; first < inputs.size(); first += batch) {
        std::vector<ViewRender> renders;
        for (size_t i = first; i < std::min(inputs.size(), first + batch); ++i) {
            TESSERA_TRY(ViewRender render,
                        renderAndWrite(scene, inputs[i], o.out / "images", gt, o.samples));
            renders.push_back(std::move(render));
        }
        std::vector<std::vector<PointCandidate>> candidates =
            samplePoints(scene, inputs, renders, first, points, o.seed);
        renders.clear();
        for (const std::vector<PointCandidate>& view : candidates) {
            TESSERA_CHECK(writer.add(view));
            progress.advance();
        }
    }
    TESSERA_CHECK(writer.finish());
    return writer.stats();
}

// Everything that determines the bytes, and nothing that does not (no threads, no time).
nlohmann::json captureJson(const SynthScene& scene, const std::string& recipeText,
                           const SynthOptions& o, const std::vector<SynthView>& inputs,
                           const std::vector<SynthView>& tests, const PointCloudStats& stats) {
    nlohmann::json classes = nlohmann::json::object();
    for (int c = 0; c < kSurfaceClassCount; ++c)
        classes[std::to_string(c)] = surfaceClassName(static_cast<SurfaceClass>(c));
    nlohmann::json out = {
        {"generator", "tessera-bake synth " TESSERA_VERSION},
        {"scene", scene.recipe().name},
        {"recipe", nlohmann::json::parse(recipeText, nullptr, false)},
        {"seed", o.seed},
        {"options",
         {{"views", o.views},
          {"testViews", o.testViews},
          {"width", o.width},
          {"height", o.height},
          {"samples", o.samples},
          {"pointSpacing", o.pointSpacing}}},
        {"depth",
         {{"file", "gt/depth/<image stem>.tiff"},
          {"type", "float32 camera z, metres"},
          {"sky", 0}}},
        {"classes", classes},
        {"inputViews", viewsJson(inputs)},
        {"testViews", viewsJson(tests)},
        {"points",
         {{"count", stats.points},
          {"observations", stats.observations},
          {"outliers", stats.outliers}}},
    };
    const ibr::Lens& lens = inputs.front().lens;
    if (!lens.isPinhole()) {
        out["lens"] = {{"model", std::string(ibr::lensModelName(lens.model))}, {"coefficients", lens.coefficients}};
        out.erase("depth");
        out.erase("classes");
    }
    return out;
}

}  // namespace

Result<SynthSummary> runSynth(const SynthOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    TESSERA_CHECK(checkOptions(o));
    const fs::path recipePath = sceneRecipePath(o.scene);
    TESSERA_TRY(std::string recipeText, readTextFile(recipePath));
    TESSERA_TRY(SceneRecipe parsed, parseSceneRecipe(recipeText, recipePath));
    // A fixed scene seen by more views only lengthens every track (quadratic observations);
    // more views need a scene that grows with them.
    if (!parsed.repeat && o.views > kMaxFixedSceneViews)
        return makeError("synth: --views {} over the fixed scene '{}': at most {}; a scene that "
                         "grows with its views (--scene long-street) takes up to {}",
                         o.views, parsed.name, kMaxFixedSceneViews, kMaxRepeatedViews);
    const int copies = repeatCopies(parsed, o.views);
    const SceneRecipe recipe = repeatedForViews(std::move(parsed), o.views);
    if (recipe.repeat)
        logInfo("synth: '{}' repeats its geometry {} times along a {:.0f} m walk", recipe.name,
                copies, double((o.views - 1) * recipe.repeat->viewSpacing));
    std::optional<tbb::global_control> threadLimit;
    if (o.threads > 0)
        threadLimit.emplace(tbb::global_control::max_allowed_parallelism,
                            static_cast<size_t>(o.threads));

    const SynthScene scene(recipe, o.seed);
    const ibr::Intrinsics k = synthIntrinsics(scene.recipe().camera, o.width, o.height);
    TESSERA_TRY(const ibr::Lens lens, parseSynthLens(o.lens));
    std::vector<SynthView> inputs = makeInputViews(scene.recipe().camera, k, o.views, o.seed);
    std::vector<SynthView> tests = makeTestViews(scene.recipe().camera, k, o.testViews, o.seed);
    for (auto* views : {&inputs, &tests})
        for (SynthView& view : *views) view.lens = lens;
    logInfo("synth: scene '{}' ({} primitives), {} input + {} test views at {}x{}, {} spp",
            scene.recipe().name, scene.primitiveCount(), o.views, o.testViews, o.width, o.height,
            o.samples);

    TESSERA_CHECK(prepareOutput(o.out));
    const fs::path gt = o.out / "gt";
    for (const fs::path& d : {o.out / "images", o.out / "sparse", gt / "sparse", gt / "images"})
        TESSERA_CHECK(makeDirs(d));
    if (lens.isPinhole())
        for (const fs::path& d : {gt / "depth", gt / "classes"}) TESSERA_CHECK(makeDirs(d));

    PointCloudStats stats;
    {
        Progress progress("synth", inputs.size() + tests.size(), "views");
        TESSERA_TRY(stats, writeInputViews(scene, inputs, k, o, progress));
        // The test views need no points: each is rendered, written and dropped.
        for (const SynthView& view : tests) {
            TESSERA_CHECK(renderAndWrite(scene, view, gt / "images", gt, o.samples));
            progress.advance();
        }
        progress.finish();
    }
    TESSERA_CHECK(
        colmap::writeModel(camerasModel(tests, k, lens), gt / "sparse", colmap::ModelFormat::Text));
    TESSERA_CHECK(writeTextFileAtomic(gt / "README.md", groundTruthReadme()));
    const nlohmann::json capture = captureJson(scene, recipeText, o, inputs, tests, stats);
    TESSERA_CHECK(writeTextFileAtomic(o.out / "capture.json", capture.dump(2) + "\n"));

    SynthSummary summary;
    summary.views = o.views;
    summary.testViews = o.testViews;
    summary.points = stats.points;
    summary.observations = stats.observations;
    summary.outliers = stats.outliers;
    summary.primitives = scene.primitiveCount();
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.outputBytes = folderBytes(o.out);
    return summary;
}

}  // namespace tessera::synth
