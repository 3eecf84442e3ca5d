#include "pipeline/Bake.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "pipeline/Pack.h"
#include "pipeline/SpatialOrder.h"
#include "tessera/core/Hash.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::baker {
namespace fs = std::filesystem;

nlohmann::json BakeOptions::toJson() const {
    const char* slic[] = {"slic", "slico", "mslic"};
    return {
        {"max_size", import.maxSize},
        {"holdout", import.holdout},
        {"max_views", import.maxViews},
        {"dense", import.useDense},
        {"superpixels",
         {{"algorithm", slic[static_cast<int>(superpixels.algorithm)]},
          {"region_size", superpixels.regionSize},
          {"ruler", superpixels.ruler},
          {"iterations", superpixels.iterations}}},
        {"depth_samples", {{"max_reprojection_px", depthSamples.maxReprojectionErrorPx}}},
        {"synthesis",
         {{"target_fraction", synthesis.targetFraction},
          {"candidates", synthesis.candidateCount},
          {"sources", synthesis.sourceCount},
          {"max_inverse_depth_ratio", synthesis.maxInverseDepthRatio},
          {"sky", synthesis.skyEnabled}}},
        {"geometry",
         {{"ransac_threshold", geometry.ransac.inlierThreshold},
          {"ransac_min_points", geometry.ransac.minPoints},
          {"ransac_min_inliers", geometry.ransac.minInliers},
          {"max_grazing_deg", geometry.maxGrazingAngleDegrees},
          {"warp_cell", geometry.warpCellSize},
          {"warp_similarity_weight", geometry.warp.similarityWeight}}},
        {"selection",
         {{"sigma_geom", selection.likelihood.sigmaGeom},
          {"sigma_photo", selection.likelihood.sigmaPhoto},
          {"sigma_photo_planar", selection.likelihood.sigmaPhotoPlanar},
          {"prior", selection.likelihood.prior},
          {"neighbours", selection.neighbours}}},
    };
}

namespace {

// Runs fn(view) for the listed views in parallel with a progress bar; the first error (in
// view order) wins. Returns the stage time.
template <class Fn>
Result<double> forEachView(const char* stage, const std::vector<size_t>& views,
                           const std::vector<std::string>& names, Fn fn) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::optional<Error>> errors(views.size());
    {
        Progress progress(stage, views.size(), "views");
        tbb::parallel_for(size_t{0}, views.size(), [&](size_t k) {
            const size_t v = views[k];
            Status s = fn(v);
            if (!s) errors[k] = s.error().withContext(fmt::format("{} ({})", names[v], stage));
            progress.advance();
        });
    }
    for (auto& e : errors)
        if (e) return *e;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Result<BakeReport> bakeCapture(const fs::path& capturePath, const fs::path& outPath,
                               const BakeOptions& options, const std::optional<ShardSpec>& shard) {
    const auto start = std::chrono::steady_clock::now();
    BakeReport report;
    report.shard = shard;
    auto timed = [&](const char* stage, double seconds) { report.stages.push_back({stage, seconds}); };

    auto t0 = std::chrono::steady_clock::now();
    ImportOptions import = options.import;
    import.minImageSide = std::max(import.minImageSide, options.superpixels.regionSize);
    import.loadImages = false;  // only the images this run needs, below
    TESSERA_TRY(Capture capture, importCapture(capturePath, import));
    const size_t n = capture.views.size();
    std::vector<std::string> names;
    std::vector<Eigen::Vector3d> centres;
    for (const auto& v : capture.views) {
        names.push_back(v.name);
        centres.push_back(v.camera.centre());
    }

    // The views baked here (all, or the shard's) and those computed for their selection:
    // themselves and the views they are scored against.
    std::vector<size_t> own(n);
    for (size_t v = 0; v < n; ++v) own[v] = v;
    if (shard) {
        if (shard->count > n)
            return makeError("{}: --shard {}/{}: the capture has only {} views to bake, fewer than {} shards",
                             capturePath.string(), shard->index, shard->count, n, shard->count);
        own = spatialPartition(centres, shard->count)[shard->index];
    }
    const auto neighbours = nearestViews(centres, options.selection.neighbours);
    std::vector<char> isNeeded(n, 0);
    for (size_t j : own) {
        isNeeded[j] = 1;
        for (int i : neighbours[j]) isNeeded[static_cast<size_t>(i)] = 1;
    }
    std::vector<size_t> needed;
    for (size_t v = 0; v < n; ++v)
        if (isNeeded[v]) needed.push_back(v);
    TESSERA_CHECK(loadImages(capture, needed));
    timed("import", secondsSince(t0));
    for (size_t v : own)
        report.megapixels += capture.views[v].image.cols * static_cast<double>(capture.views[v].image.rows) / 1e6;

    std::vector<SuperpixelResult> superpixels(n);
    TESSERA_TRY(double tSp, forEachView("superpixels", needed, names, [&](size_t v) -> Status {
        TESSERA_TRY(superpixels[v], computeSuperpixels(capture.views[v].image, options.superpixels));
        return {};
    }));
    timed("superpixels", tSp);

    std::vector<DepthSampleResult> samples(n);
    TESSERA_TRY(double tDs, forEachView("depth samples", needed, names, [&](size_t v) -> Status {
        TESSERA_TRY(samples[v], computeDepthSamples(superpixels[v], capture.views[v].camera,
                                                    capture.views[v].observations, options.depthSamples));
        return {};
    }));
    timed("depth samples", tDs);

    std::vector<DepthSynthesisResult> synthetic(n);
    TESSERA_TRY(double tSy, forEachView("depth synthesis", needed, names, [&](size_t v) -> Status {
        TESSERA_TRY(synthetic[v], synthesiseDepth(superpixels[v], samples[v], options.synthesis));
        return {};
    }));
    timed("depth synthesis", tSy);

    std::vector<ViewGeometry> geometry(n);
    TESSERA_TRY(double tGe, forEachView("geometry", needed, names, [&](size_t v) -> Status {
        TESSERA_TRY(geometry[v], buildGeometry(capture.views[v].camera, superpixels[v], samples[v],
                                               synthetic[v], options.geometry));
        return {};
    }));
    timed("geometry", tGe);

    t0 = std::chrono::steady_clock::now();
    std::vector<SelectionInput> selectionInputs;
    for (size_t v = 0; v < n; ++v)
        selectionInputs.push_back({&capture.views[v], isNeeded[v] ? &superpixels[v] : nullptr,
                                   isNeeded[v] ? &geometry[v] : nullptr});
    TESSERA_TRY(auto selection, selectLabels(selectionInputs, options.selection, own));
    timed("selection", secondsSince(t0));

    t0 = std::chrono::steady_clock::now();
    std::vector<PackInput> packInputs;
    for (size_t v : own)
        packInputs.push_back({&capture.views[v], &superpixels[v], &geometry[v], &selection[v]});
    if (shard) {
        ShardRecord record;
        record.spec = *shard;
        record.viewCount = n;
        record.views.assign(own.begin(), own.end());
        TESSERA_TRY(uint64_t fingerprint, captureFingerprint(capture));
        record.captureFingerprint = hex64(fingerprint);
        record.optionsHash = hex64(hash64(options.toJson().dump()));
        TESSERA_TRY(report.packageBytes,
                    writeShardPackage(outPath, capture, packInputs, options.toJson(), record.toJson()));
    } else {
        TESSERA_TRY(report.packageBytes, writePackage(outPath, capture, packInputs, options.toJson()));
    }
    timed("pack", secondsSince(t0));

    report.views = own.size();
    report.computed = needed.size();
    report.heldOut = capture.heldOut.size();
    report.points = capture.pointCount;
    for (size_t v : own) {
        report.viewNames.push_back(names[v]);
        std::array<uint32_t, 3> counts{};
        for (const auto& d : selection[v].decisions) ++counts[static_cast<size_t>(d.label)];
        report.labelCounts.push_back(counts);
    }
    if (capture.hasGroundTruth && fs::is_directory(capturePath / "gt" / "classes")) {
        std::vector<std::vector<bool>> syntheticOnly(n);
        std::vector<ConfusionInput> inputs;
        for (size_t v : own) {
            for (const auto& g : geometry[v].superpixels) syntheticOnly[v].push_back(g.syntheticDepth);
            inputs.push_back({names[v], &superpixels[v], &selection[v], &syntheticOnly[v]});
        }
        TESSERA_TRY(report.confusion, labelConfusion(capturePath, inputs));
    }
    report.totalSeconds = secondsSince(start);
    return report;
}

std::string formatLabelTable(const std::vector<std::array<uint32_t, 3>>& counts) {
    std::vector<std::array<uint64_t, 3>> wide;
    for (const auto& c : counts) wide.push_back({c[0], c[1], c[2]});
    return formatLabelTable(computeLabelTable(wide));
}

std::string formatStageTimes(const BakeReport& report) {
    std::string out;
    for (const auto& s : report.stages) out += fmt::format("  {:<16} {:8.2f} s\n", s.stage, s.seconds);
    out += fmt::format("  {:<16} {:8.2f} s  ({:.2f} s per megapixel, {:.2f} MP in {} views)\n", "total",
                       report.totalSeconds, report.totalSeconds / std::max(1e-9, report.megapixels),
                       report.megapixels, report.views);
    return out;
}

}  // namespace tessera::baker
