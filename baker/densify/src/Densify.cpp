#include "densify/Densify.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <span>

#include "ViewStream.h"
#include "densify/DenseCloudWriter.h"
#include "densify/DepthMapFile.h"
#include "densify/ErrorHistogram.h"
#include "import/CaptureImport.h"
#include "import/MemoryBudget.h"
#include "import/PointObservation.h"
#include "shard/SpatialOrder.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"

namespace tessera::densify {

namespace fs = std::filesystem;

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Depth range of a view from the sparse points it observes, widened so that surfaces just
// outside the sampled points still fall inside the sweep.
void setDepthRange(StereoView& view, const std::vector<baker::PointObservation>& observations) {
    std::vector<double> depths;
    for (const auto& o : observations) {
        const double d = view.camera.depthOf(o.world);
        if (d > 0) depths.push_back(d);
    }
    if (depths.size() < 8) return;  // no range: the view gets no depth map
    std::sort(depths.begin(), depths.end());
    view.minDepth = depths[depths.size() / 50] * 0.75;
    view.maxDepth = depths[depths.size() - 1 - depths.size() / 50] * 1.33;
}

// The fused points go straight to the output files; of their reprojection errors only a
// histogram is kept (bins of 1/1024 px up to 64 px), for the median the summary reports:
// a capture's points and observations need not fit in memory.
class StreamedCloud final : public FusionSink {
public:
    explicit StreamedCloud(DenseCloudWriter& writer) : m_writer(writer) {}

    void add(FusedPoint&& point, std::span<const float> errors) override {
        m_writer.add(point);
        for (float e : errors) m_errors.add(e);
    }
    const ErrorHistogram& errors() const { return m_errors; }

private:
    DenseCloudWriter& m_writer;
    ErrorHistogram m_errors{1.0 / 1024, 64};
};

// The shard's views: the views along a space-filling curve of their centres, cut into
// `count` blocks, as the bake's shards are.
std::vector<size_t> shardViews(const std::vector<StereoView>& views, const baker::ShardSpec& shard) {
    std::vector<Eigen::Vector3d> centres;
    for (const StereoView& v : views) centres.push_back(v.camera.centre());
    return baker::spatialPartition(centres, shard.count)[shard.index];
}

}  // namespace

Result<DensifySummary> runDensify(const DensifyOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    if (options.shard && options.fuse) return makeError("densify: --shard and --fuse are two steps: give one");
    DensifySummary summary;
    baker::ImportOptions import;
    import.maxSize = options.maxSize;
    import.holdout = options.holdout;
    import.useDense = false;
    import.loadImages = false;  // each view's image is loaded when a sweep first needs it
    import.loadObservations = false;  // read one view at a time below, for the depth ranges and neighbours
    TESSERA_TRY(baker::Capture capture, baker::importCapture(options.capture, import));
    summary.sparsePoints = capture.modelPoints;
    {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        summary.importRssBytes = static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // Linux: kilobytes
    }

    std::vector<StereoView> views(capture.views.size());
    std::vector<ibr::Camera> cameras;
    for (size_t v = 0; v < views.size(); ++v) {
        baker::InputView& in = capture.views[v];
        StereoView& sv = views[v];
        sv.name = in.name;
        sv.visIndex = in.modelIndex;
        sv.camera = in.camera;
        const uint64_t width = in.source.camera.width, height = in.source.camera.height;
        sv.scaleToOriginal = static_cast<double>(width) / in.camera.width();
        summary.megapixels += static_cast<double>(width * height) / 1e6;
        TESSERA_TRY(const auto observations, baker::loadObservations(in));
        setDepthRange(sv, observations);
        summary.sparseObservations += baker::sortedPointIds(observations).size();
        cameras.push_back(sv.camera);
    }
    // A view's points, read again from the import's observation file when the neighbour
    // choice needs them (it keeps a few dozen views' at a time).
    const ViewPointsLoader loadPoints = [&](size_t v) -> Result<ViewPoints> {
        TESSERA_TRY(auto observations, baker::loadObservations(capture.views[v]));
        std::sort(observations.begin(), observations.end(),
                  [](const auto& a, const auto& b) { return a.pointId < b.pointId; });
        ViewPoints points;
        for (const auto& o : observations)
            if (points.ids.empty() || points.ids.back() != o.pointId) {
                points.ids.push_back(o.pointId);
                points.positions.push_back(o.world);
            }
        return points;
    };
    TESSERA_TRY(const auto neighbours, selectNeighbours(cameras, loadPoints, options.neighbours));
    for (size_t v = 0; v < views.size(); ++v) {
        views[v].neighbours = neighbours[v];
        if (neighbours[v].empty())
            logInfo("densify: warning: {}: no neighbour with enough shared points and baseline; no depth",
                    views[v].name);
    }
    summary.views = views.size();

    if (options.shard && (options.shard->count == 0 || options.shard->count > views.size() ||
                          options.shard->index >= options.shard->count))
        return makeError("densify: --shard {}/{}: the capture has {} views to densify, so at most {} shards",
                         options.shard->index, options.shard->count, views.size(), views.size());
    if (options.fuse) {
        // Every view's depth map, as the shards wrote them.
        std::vector<std::string> missing;
        for (size_t v = 0; v < views.size(); ++v)
            if (!fs::exists(depthMapPath(options.capture, views[v].visIndex)))
                missing.push_back(fmt::format("{} ({})", depthMapPath(options.capture, views[v].visIndex).string(),
                                              views[v].name));
        if (!missing.empty())
            return makeError("densify --fuse: {} of {} views have no depth map yet, first {}: run their "
                             "densify --shard first",
                             missing.size(), views.size(), missing.front());
    }

    summary.memoryBudget = options.memoryBudget ? options.memoryBudget : baker::defaultMemoryBudget();
    const size_t threads = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    const size_t block = options.blockViews ? options.blockViews : 4 * std::max<size_t>(1, threads);
    ViewStream stream(capture, views, options, summary.memoryBudget, block, options.fuse);
    auto takeReport = [&] {
        const StreamReport& r = stream.report();
        summary.peakResidentBytes = r.peakBytes;
        summary.peakDepthMapBytes = r.peakDepthMapBytes;
        summary.largestViewBytes = r.largestViewBytes;
        summary.sweeps = r.sweeps;
        summary.recomputed = r.recomputed;
    };
    if (options.shard) {
        const auto sweepStart = std::chrono::steady_clock::now();
        const std::vector<size_t> todo = shardViews(views, *options.shard);
        TESSERA_TRY(size_t kept, stream.sweepShard(todo));
        if (kept > 0) logInfo("densify: {} of the shard's {} depth maps were already there: kept", kept, todo.size());
        summary.sweepSeconds = secondsSince(sweepStart);
        summary.shardViews = todo.size();
        summary.written = depthMapPath(options.capture, 0).parent_path();
        takeReport();
        summary.seconds = secondsSince(start);
        return summary;
    }
    summary.written = options.out.empty() ? options.capture / "dense" / "points.ply" : options.out;
    std::error_code ec;
    fs::create_directories(summary.written.parent_path(), ec);
    if (ec)
        return makeError("{}: cannot create folder: {}", summary.written.parent_path().string(),
                         ec.message());
    TESSERA_TRY(DenseCloudWriter writer, DenseCloudWriter::create(summary.written));
    StreamedCloud cloud(writer);
    TESSERA_CHECK(stream.fuseAll(cloud));
    TESSERA_CHECK(writer.finish());
    summary.sweepSeconds = stream.report().sweepSeconds;
    takeReport();
    summary.densePoints = writer.points();
    summary.denseObservations = cloud.errors().count();
    summary.medianReprojectionError = cloud.errors().median();
    summary.rawAccuracy = stream.rawAccuracy();
    summary.filteredAccuracy = stream.filteredAccuracy();
    summary.seconds = secondsSince(start);
    return summary;
}

}  // namespace tessera::densify
