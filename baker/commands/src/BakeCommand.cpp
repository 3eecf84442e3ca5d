#include <fmt/format.h>
#include <opencv2/core/utility.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "bake/Bake.h"
#include "commands/CommandRegistry.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"

namespace tessera::baker {

namespace {

Result<std::array<double, kLabelCount>> parsePrior(const std::string& text) {
    std::array<double, kLabelCount> prior{};
    std::stringstream in(text);
    std::string item;
    for (size_t i = 0; i < prior.size(); ++i) {
        if (!std::getline(in, item, ','))
            return makeError("--prior: expected four numbers (FPLAN,PLAN,SWARP,MESH), got '{}'", text);
        try {
            prior[i] = std::stod(item);
        } catch (...) {
            return makeError("--prior: '{}' is not a number", item);
        }
        if (!(prior[i] >= 0)) return makeError("--prior: values must be >= 0");
    }
    if (std::getline(in, item)) return makeError("--prior: expected four numbers (FPLAN,PLAN,SWARP,MESH), got '{}'", text);
    if (prior[0] + prior[1] + prior[2] + prior[3] <= 0) return makeError("--prior: values must not all be 0");
    return prior;
}

// A size in pixels, or 0 for "auto" (the bake chooses it from the capture's depth).
Result<int> parseSuperpixelSize(const std::string& text) {
    if (text == "auto") return 0;
    size_t used = 0;
    int size = 0;
    try {
        size = std::stoi(text, &used);
    } catch (...) {
        used = 0;
    }
    if (used != text.size() || size < 2 || size > 4096)
        return makeError("--superpixel-size: '{}' is not auto or a size from 2 to 4096 pixels", text);
    return size;
}

}  // namespace

Result<uint64_t> parseByteSize(const std::string& text, const std::string& option) {
    size_t used = 0;
    double value = 0;
    try {
        value = std::stod(text, &used);
    } catch (...) {
        return makeError("{}: '{}' is not a size (bytes, or a number with K, M, G or T)", option, text);
    }
    std::string suffix = text.substr(used);
    if (!suffix.empty() && (suffix.back() == 'B' || suffix.back() == 'b')) suffix.pop_back();
    if (!suffix.empty() && (suffix.back() == 'i')) suffix.pop_back();  // "GiB" as "G"
    double scale = 1;
    if (suffix.size() > 1) return makeError("{}: '{}': unknown unit", option, text);
    if (suffix.size() == 1) {
        const std::string units = "KMGT";
        const auto at = units.find(static_cast<char>(std::toupper(static_cast<unsigned char>(suffix[0]))));
        if (at == std::string::npos) return makeError("{}: '{}': unknown unit '{}'", option, text, suffix);
        scale = std::pow(1024.0, static_cast<double>(at + 1));
    }
    const double bytes = value * scale;
    if (!(bytes >= 1) || bytes > 1e18) return makeError("{}: '{}' is not a size from 1 byte to 1 EB", option, text);
    return static_cast<uint64_t>(bytes);
}

namespace {

// What `bake` reads from its command line.
struct BakeCommandOptions {
    std::string capture;
    std::string out;
    std::string prior = "1,1,1,0";
    bool noMesh = false;
    std::string slic = "slic";
    std::string superpixelSize = "auto";
    int threads = 0;
    bool noDense = false;
    bool noDenseVisibility = false;
    std::string shard;
    std::string memoryBudget;
    BakeOptions bake;
};

// Runs `bake` with the options its command line gave.
Status runBake(const BakeCommandOptions& o) {
    TESSERA_CHECK(checkOutputFile(o.out, "--out"));
    BakeOptions options = o.bake;
    options.import.useDense = !o.noDense;
    options.import.denseVisibility.enabled = !o.noDenseVisibility;
    TESSERA_TRY(options.selection.likelihood.prior, parsePrior(o.prior));
    options.geometry.meshEnabled = !o.noMesh;
    if (o.slic == "slic") options.superpixels.algorithm = SlicAlgorithm::Slic;
    else if (o.slic == "slico") options.superpixels.algorithm = SlicAlgorithm::Slico;
    else if (o.slic == "mslic") options.superpixels.algorithm = SlicAlgorithm::Mslic;
    else return makeError("--slic: unknown variant '{}' (slic, slico, mslic)", o.slic);
    TESSERA_TRY(options.superpixels.regionSize, parseSuperpixelSize(o.superpixelSize));
    if (o.threads < 0) return makeError("--threads must be >= 0");
    if (o.bake.import.maxImagePixels < 1) return makeError("--max-image-pixels must be >= 1");
    const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
    cv::setNumThreads(threads);

    BakeRun run;
    if (!o.shard.empty()) {
        TESSERA_TRY(run.shard, parseShardSpec(o.shard));
    }
    if (!o.memoryBudget.empty()) {
        TESSERA_TRY(run.memoryBudget, parseByteSize(o.memoryBudget, "--memory-budget"));
    }
    const std::optional<ShardSpec>& shard = run.shard;

    TESSERA_TRY(BakeReport report, bakeCapture(o.capture, o.out, options, run));
    if (shard)
        logInfo("shard {}/{}: baked {} views ({} computed for their selection) into {} ({:.1f} MB)",
                shard->index, shard->count, report.views, report.computed, o.out, report.packageBytes / 1e6);
    else
        logInfo("baked {} views ({} held out, {} points) into {} ({:.1f} MB)", report.views, report.heldOut,
                report.points, o.out, report.packageBytes / 1e6);
    logInfo("stage times:\n{}", formatStageTimes(report));
    logInfo("{}", formatSynthesisCounts(report));
    logInfo("labels:\n{}", formatLabelTable(report.labelCounts));
    if (report.confusion)
        logInfo("labels by ground-truth class (synthetic capture):\n{}", report.confusion->format());
    return {};
}

}  // namespace

Command registerBakeCommand(CLI::App& root) {
    auto o = std::make_shared<BakeCommandOptions>();
    BakeOptions& b = o->bake;
    CLI::App* app = root.add_subcommand(
        "bake", "Bake a capture (images/ + sparse/) into a scene package: superpixels, depth "
                "synthesis, FPLAN/PLAN/SWARP, and the MAP choice of a method per superpixel");
    app->add_option("capture", o->capture, "Capture folder (images/, sparse/ or sparse/0, optional dense/, gt/)")
        ->required();
    app->add_option("-o,--out", o->out, "Output scene package (.tpk)")->required();
    app->add_option("--shard", o->shard,
                    "Bake only shard I of N (I counted from 0, as SLURM_ARRAY_TASK_ID and "
                    "JOB_COMPLETION_INDEX count) into a shard package for `merge`; the views are cut "
                    "into N spatially coherent shards by their camera centres, the same in every task")
        ->type_name("I/N");
    app->add_option("--memory-budget", o->memoryBudget,
                    "View data kept in memory at most, in bytes (suffixes K, M, G, T: powers of 1024; "
                    "default: half the machine's RAM); over it, views needed last are dropped and computed "
                    "again when needed. The output does not depend on it")
        ->type_name("BYTES");
    app->add_option("--threads", o->threads, "Worker threads (0: all cores); the output does not depend on it")
        ->capture_default_str();
    auto* input = "Input";
    app->add_option("--max-size", b.import.maxSize, "Downscale images so the long side is at most this (0: keep)")
        ->capture_default_str()->group(input);
    app->add_option("--holdout", b.import.holdout,
                    "Views kept out of the bake for evaluation: none, every8, or NAME,NAME,...")
        ->capture_default_str()->group(input);
    app->add_option("--max-views", b.import.maxViews,
                    "Bake at most this many views, evenly spaced (0: all); for quick previews")
        ->capture_default_str()->group(input);
    app->add_option("--dense", b.import.densePoints,
                    "Dense points PLY with a .vis beside it (default: dense/points.ply or dense/fused.ply if present)")
        ->group(input);
    app->add_flag("--no-dense", o->noDense, "Ignore dense points even if present")->group(input);
    app->add_flag("--no-dense-visibility", o->noDenseVisibility,
                  "Use each dense point only in the views its .vis lists, not also in the baked views where it is "
                  "the front surface, has the photo's colour, and adds depth that the view's own stereo lacks "
                  "(none there, or only behind it)")
        ->group(input);
    app->add_option("--max-image-pixels", b.import.maxImagePixels,
                    "Refuse cameras and photos with more pixels than this (checked before decoding)")
        ->capture_default_str()->group(input);
    auto* seg = "Superpixels";
    app->add_option("--superpixel-size", o->superpixelSize,
                    "SLIC region size in pixels, or auto: 24 at 1536x1024 and in proportion on smaller photos (a "
                    "superpixel covers the same share of a view), down to 8, but never smaller than holds 20 of the "
                    "capture's well-seen dense-stereo samples on average (densify's; without them, 24)")
        ->capture_default_str()->group(seg);
    app->add_option("--compactness", b.superpixels.ruler, "SLIC compactness (ruler)")->capture_default_str()->group(seg);
    app->add_option("--slic", o->slic, "SLIC variant: slic, slico, mslic")->capture_default_str()->group(seg);
    auto* depth = "Depth";
    app->add_option("--min-sample-views", b.depthSamples.minViews,
                    "Dense points seen by fewer views are weak samples: dropped from superpixels with better-seen samples, and from those with no other unless --min-weak-samples (default: two-view points; 0: keep every sample)")
        ->capture_default_str()->group(depth);
    app->add_option("--min-well-seen-share", b.depthSamples.minWellSeenShare,
                    "Weak samples are dropped only in views where at least this share of the dense samples is well seen (0: in every view)")
        ->capture_default_str()->group(depth);
    app->add_option("--min-weak-samples", b.depthSamples.minWeakSamples,
                    "A superpixel whose samples are all weak keeps them where it has this many (default: never; it gets synthesised depth)")
        ->group(depth);
    app->add_option("--synth-fraction", b.synthesis.targetFraction,
                    "Superpixels with fewer real samples than this fraction of their pixels get synthetic depth (0: only those with none; the literature's 0.005 lets synthetic depth outvote a superpixel's few real samples)")
        ->capture_default_str()->group(depth);
    app->add_option("--synth-max-ratio", b.synthesis.maxInverseDepthRatio,
                    "Sources whose inverse depths differ more than this ratio are inconsistent")
        ->capture_default_str()->group(depth);
    auto* geo = "Geometry";
    app->add_option("--ransac-threshold", b.geometry.ransac.inlierThreshold,
                    "PLAN inlier distance, relative to depth")->capture_default_str()->group(geo);
    app->add_option("--ransac-min-points", b.geometry.ransac.minPoints, "PLAN needs at least this many real points")
        ->capture_default_str()->group(geo);
    app->add_option("--max-grazing", b.geometry.maxGrazingAngleDegrees,
                    "PLAN rejected beyond this viewing angle (degrees)")->capture_default_str()->group(geo);
    app->add_option("--warp-cell", b.geometry.warpCellSize, "SWARP mesh cell size in pixels")
        ->capture_default_str()->group(geo);
    app->add_option("--warp-similarity", b.geometry.warp.similarityWeight, "SWARP shape-preserving weight w_s")
        ->capture_default_str()->group(geo);
    app->add_option("--mesh-cell", b.geometry.depthMesh.cellSize, "MESH grid cell size in pixels")
        ->capture_default_str()->check(CLI::Range(1.0, 256.0))->group(geo);
    app->add_option("--mesh-min-samples", b.geometry.depthMesh.minSamples,
                    "MESH needs at least this many real points in the superpixel")
        ->capture_default_str()->check(CLI::Range(3, 100000))->group(geo);
    app->add_flag("--no-mesh", o->noMesh, "Offer only the paper's three methods (no MESH label)")->group(geo);
    auto* sel = "Selection (paper Eq. 10-13)";
    app->add_option("--sigma-geom", b.selection.likelihood.sigmaGeom, "Geometric sigma, pixels")
        ->capture_default_str()->group(sel);
    app->add_option("--sigma-photo", b.selection.likelihood.sigmaPhoto, "Photometric sigma2 for SWARP (colour MSE)")
        ->capture_default_str()->group(sel);
    app->add_option("--sigma-photo-planar", b.selection.likelihood.sigmaPhotoPlanar,
                    "Photometric sigma2 for FPLAN and PLAN (smaller: planar wins ties)")
        ->capture_default_str()->group(sel);
    app->add_option("--prior", o->prior, "Prior p(l) for FPLAN,PLAN,SWARP,MESH (1,1,1,1 lets the selection choose MESH)")->capture_default_str()->group(sel);
    app->add_option("--neighbours", b.selection.neighbours,
                    "Score against the K nearest views (0: all when <= 30 views, else 30)")
        ->capture_default_str()->group(sel);

    return Command{app, [o]() { return runBake(*o); }};
}

}  // namespace tessera::baker
