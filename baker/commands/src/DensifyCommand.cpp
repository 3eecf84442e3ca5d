#include <fmt/format.h>
#include <opencv2/core/utility.hpp>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <memory>
#include <string>
#include <thread>

#include "commands/CommandRegistry.h"
#include "densify/Densify.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"

namespace tessera::baker {

namespace {

std::string accuracyText(const densify::DepthAccuracy& a) {
    return fmt::format("median relative depth error {:.4f}, {:.1f} % within 1 %, completeness {:.1f} %",
                       a.medianRelativeError, 100 * a.within1Percent, 100 * a.completeness);
}

std::string megabytes(uint64_t bytes) { return fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6); }

uint64_t peakRssBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // Linux: kilobytes
}

}  // namespace

Command registerDensifyCommand(CLI::App& root) {
    auto o = std::make_shared<densify::DensifyOptions>();
    auto threads = std::make_shared<int>(0);
    auto budget = std::make_shared<std::string>();
    CLI::App* app = root.add_subcommand(
        "densify",
        "Quasi-dense points with visibility from a calibrated capture (CPU plane-sweep stereo) "
        "-> CAPTURE/dense/points.ply + .vis, which bake imports");
    app->add_option("capture", o->capture, "Capture folder (images/, sparse/)")->required();
    app->add_option("--out", o->out, "Output PLY (default CAPTURE/dense/points.ply)");
    app->add_option("--max-size", o->maxSize,
                    "Working resolution: long side in pixels (0: the images' size)")
        ->capture_default_str();
    app->add_option("--holdout", o->holdout,
                    "Leave these views out of the stereo, as bake --holdout does (none, every8, "
                    "or a comma-separated list of names)")
        ->capture_default_str();
    app->add_option("--neighbours", o->neighbours.count, "Views each view is matched against")
        ->capture_default_str();
    app->add_option("--neighbour-candidates", o->neighbours.candidates,
                    "Views compared with each view to choose them: its nearest by camera centre "
                    "(0: every view; time and memory grow with the capture then)")
        ->capture_default_str();
    app->add_option("--window", o->sweep.windowRadius, "ZNCC window radius in pixels")
        ->capture_default_str();
    app->add_option("--min-zncc", o->sweep.minScore, "Photo-consistency a depth needs (-1..1)")
        ->capture_default_str();
    app->add_option("--min-consistent", o->consistency.minConsistentViews,
                    "Neighbours whose depth maps must agree with a depth")
        ->capture_default_str();
    app->add_option("--max-depth-error", o->consistency.maxRelativeDepth,
                    "Relative depth difference within which two views agree")
        ->capture_default_str();
    app->add_option("--max-depths", o->sweep.maxDepths, "Most depth hypotheses per view")
        ->capture_default_str();
    app->add_option("--step", o->fusion.step, "One point per STEP x STEP working pixels at most")
        ->capture_default_str();
    app->add_option("--threads", *threads, "Worker threads (0: all cores); the points do not depend on it")
        ->capture_default_str();
    app->add_option("--memory-budget", *budget,
                    "View data (images, depth maps) kept in memory at most, in bytes (suffixes K, M, G, T: "
                    "powers of 1024; default: half the machine's RAM); over it, what is needed last is dropped "
                    "and computed again when needed. The points do not depend on it")
        ->type_name("BYTES");
    auto shard = std::make_shared<std::string>();
    app->add_option("--shard", *shard,
                    "Compute only shard I of N (0-based, I/N) of the depth maps, into "
                    "CAPTURE/dense/depth/ (a rerun keeps the maps already there); then --fuse")
        ->group("Sharded (a cluster)");
    app->add_flag("--fuse", o->fuse,
                  "Fuse the depth maps every shard wrote into the points a single-process "
                  "densify writes (byte for byte)")
        ->group("Sharded (a cluster)");
    return Command{
        app, [o, threads, shard, budget]() -> Status {
            if (!budget->empty()) {
                TESSERA_TRY(o->memoryBudget, parseByteSize(*budget, "--memory-budget"));
            }
            if (!shard->empty()) {
                if (o->fuse) return makeError("--shard and --fuse are two steps: give one");
                TESSERA_TRY(o->shard, parseShardSpec(*shard));
                if (!o->out.empty()) return makeError("--shard writes depth maps, not points: --out goes with --fuse");
                TESSERA_CHECK(checkOutputDirectory(o->capture / "dense" / "depth", "densify --shard"));
            }
            if (o->out.empty())
                TESSERA_CHECK(checkOutputDirectory(o->capture / "dense", "densify"));
            else
                TESSERA_CHECK(checkOutputFile(o->out, "--out"));
            if (o->maxSize < 0) return makeError("--max-size must be >= 0");
            if (o->maxSize > 0 && o->maxSize < 64) return makeError("--max-size must be 0 or >= 64");
            if (o->neighbours.count < 1 || o->neighbours.count > 8)
                return makeError("--neighbours must be between 1 and 8");
            if (o->neighbours.candidates < 0) return makeError("--neighbour-candidates must be >= 0");
            if (o->sweep.windowRadius < 1 || o->sweep.windowRadius > 15)
                return makeError("--window must be between 1 and 15");
            if (o->consistency.minConsistentViews < 1 ||
                o->consistency.minConsistentViews > o->neighbours.count)
                return makeError("--min-consistent must be between 1 and --neighbours");
            if (!(o->consistency.maxRelativeDepth > 0 && o->consistency.maxRelativeDepth < 1))
                return makeError("--max-depth-error must be in (0, 1)");
            if (o->sweep.maxDepths < o->sweep.minDepths)
                return makeError("--max-depths must be >= {}", o->sweep.minDepths);
            if (o->fusion.step < 1) return makeError("--step must be >= 1");
            if (*threads < 0) return makeError("--threads must be >= 0");
            const int n = *threads > 0 ? *threads
                                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                            static_cast<size_t>(n));
            // Views run in parallel; OpenCV's own threads inside each would only contend.
            cv::setNumThreads(1);
            TESSERA_TRY(densify::DensifySummary s, densify::runDensify(*o));
            logInfo("densify: memory: budget {}, at most {} of view data resident ({} of it depth maps; one "
                    "view {}), peak RSS {} ({} when the capture was imported); {} depth maps {}, {} maps computed again "
                    "after a drop",
                    megabytes(s.memoryBudget), megabytes(s.peakResidentBytes), megabytes(s.peakDepthMapBytes),
                    megabytes(s.largestViewBytes), megabytes(peakRssBytes()), megabytes(s.importRssBytes), s.sweeps,
                    o->fuse ? "read" : "swept", s.recomputed);
            if (o->shard) {
                logInfo("densify: shard {}/{}: depth maps of its {} of {} views in {} ({:.1f} s)", o->shard->index,
                        o->shard->count, s.shardViews, s.views, s.written.string(), s.seconds);
                return {};
            }
            logInfo("densify: {} views ({:.2f} MP): {} sparse points ({} observations) -> {} dense "
                    "points ({} observations, {:.1f}x)",
                    s.views, s.megapixels, s.sparsePoints, s.sparseObservations, s.densePoints,
                    s.denseObservations,
                    s.sparseObservations ? static_cast<double>(s.denseObservations) / s.sparseObservations : 0.0);
            logInfo("densify: median reprojection error {:.3f} px; {:.1f} s ({:.1f} s in the plane sweeps), "
                    "{:.1f} s per megapixel-image",
                    s.medianReprojectionError, s.seconds, s.sweepSeconds,
                    s.megapixels > 0 ? s.seconds / s.megapixels : 0.0);
            if (s.rawAccuracy)
                logInfo("densify: ground truth, plane sweep: {}", accuracyText(*s.rawAccuracy));
            if (s.filteredAccuracy)
                logInfo("densify: ground truth, after consistency: {}", accuracyText(*s.filteredAccuracy));
            logInfo("densify: wrote {} (+ .vis)", s.written.string());
            return {};
        }};
}

}  // namespace tessera::baker
