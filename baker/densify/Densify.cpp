#include "densify/Densify.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "colmap/ColmapModel.h"
#include "densify/DenseCloudWriter.h"
#include "densify/DepthMapFile.h"
#include "pipeline/CaptureImport.h"
#include "pipeline/SpatialOrder.h"
#include "tessera/core/Hash.h"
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

double median(std::vector<float> values) {
    if (values.empty()) return 0;
    auto mid = values.begin() + static_cast<long>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

uint64_t planeHash(const cv::Mat& plane, uint64_t seed) {
    cv::Mat continuous = plane.isContinuous() ? plane : plane.clone();
    return hash64(std::span(continuous.ptr<const std::byte>(0), continuous.total() * continuous.elemSize()), seed);
}

// What a view's raw depth map is computed from: the options of the sweep and the views it
// matches, each view's grey image, camera and depth range. A depth map file with another
// key was made from another capture or with other options.
std::vector<uint64_t> depthMapKeys(const std::vector<StereoView>& views, const DensifyOptions& o) {
    const std::string optionsText =
        fmt::format("tessera densify depth v1 max-size {} holdout {} neighbours {} {} {} {} sweep {} {} {} {} {} {} {}",
                    o.maxSize, o.holdout, o.neighbours.count, o.neighbours.minAngleDegrees,
                    o.neighbours.bestAngleDegrees, o.neighbours.maxAngleDegrees, o.sweep.windowRadius,
                    o.sweep.disparityStep, o.sweep.minDepths, o.sweep.maxDepths, o.sweep.bestNeighbours,
                    o.sweep.minScore, o.sweep.minTextureStd);
    std::vector<uint64_t> own;
    for (const StereoView& v : views) {
        const ibr::Intrinsics& k = v.camera.intrinsics();
        const auto q = v.camera.quaternion();
        const auto t = v.camera.translation();
        const std::string text = fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}", v.name,
                                             v.visIndex, k.width, k.height, k.fx, k.fy, k.cx, k.cy, q.w(),
                                             q.x(), q.y(), q.z(), t.x(), t.y(), t.z(), v.minDepth,
                                             v.maxDepth, v.scaleToOriginal);
        own.push_back(planeHash(v.grey, hash64(text, hash64(optionsText))));
    }
    std::vector<uint64_t> keys;
    for (size_t v = 0; v < views.size(); ++v) {
        uint64_t key = own[v];
        for (size_t n : views[v].neighbours) key = hash64(fmt::format("{:016x} {:016x}", key, own[n]));
        keys.push_back(key);
    }
    return keys;
}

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
    baker::ImportOptions import;
    import.maxSize = options.maxSize;
    import.holdout = options.holdout;
    import.useDense = false;
    TESSERA_TRY(baker::Capture capture, baker::importCapture(options.capture, import));
    TESSERA_TRY(colmap::Model model, colmap::readModel(options.capture / "sparse"));
    std::map<std::string, uint32_t> visIndexOf;  // the .vis order: images sorted by id
    std::map<std::string, const colmap::Camera*> cameraOf;
    for (const auto& [id, image] : model.images) {
        visIndexOf[image.name] = static_cast<uint32_t>(visIndexOf.size());
        cameraOf[image.name] = &model.cameras.at(image.cameraId);
    }

    DensifySummary summary;
    summary.sparsePoints = model.points.size();
    std::vector<StereoView> views(capture.views.size());
    SparseVisibility sparse;
    std::vector<ibr::Camera> cameras;
    for (size_t v = 0; v < views.size(); ++v) {
        baker::InputView& in = capture.views[v];
        StereoView& sv = views[v];
        sv.name = in.name;
        sv.visIndex = visIndexOf.at(in.name);
        sv.camera = in.camera;
        sv.colour = in.image;
        cv::Mat grey;
        cv::cvtColor(in.image, grey, cv::COLOR_BGR2GRAY);
        grey.convertTo(sv.grey, CV_32F, 1.0 / 255);
        const colmap::Camera& original = *cameraOf.at(in.name);
        sv.scaleToOriginal = static_cast<double>(original.width) / in.camera.width();
        summary.megapixels += static_cast<double>(original.width * original.height) / 1e6;
        setDepthRange(sv, in.observations);
        std::vector<uint64_t> ids;
        for (const auto& o : in.observations) ids.push_back(o.pointId);
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        summary.sparseObservations += ids.size();
        sparse.pointsOfView.push_back(std::move(ids));
        cameras.push_back(sv.camera);
    }
    for (const auto& [id, point] : model.points) {
        sparse.pointIds.push_back(id);
        sparse.positions.push_back(point.position);
    }
    const auto neighbours = selectNeighbours(cameras, sparse, options.neighbours);
    for (size_t v = 0; v < views.size(); ++v) {
        views[v].neighbours = neighbours[v];
        if (neighbours[v].empty())
            logInfo("densify: warning: {}: no neighbour with enough shared points and baseline; no depth",
                    views[v].name);
    }
    summary.views = views.size();

    if (options.shard && options.fuse) return makeError("densify: --shard and --fuse are two steps: give one");
    if (options.shard && (options.shard->count == 0 || options.shard->count > views.size() ||
                          options.shard->index >= options.shard->count))
        return makeError("densify: --shard {}/{}: the capture has {} views to densify, so at most {} shards",
                         options.shard->index, options.shard->count, views.size(), views.size());
    const std::vector<uint64_t> keys = depthMapKeys(views, options);

    const auto sweepStart = std::chrono::steady_clock::now();
    std::vector<DepthMap> raw(views.size());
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
        Progress progress("densify: read depth maps", views.size(), "views");
        std::vector<std::optional<Error>> errors(views.size());
        tbb::parallel_for(size_t{0}, views.size(), [&](size_t v) {
            auto map = readDepthMapFile(depthMapPath(options.capture, views[v].visIndex), keys[v],
                                        views[v].grey.cols, views[v].grey.rows);
            if (map) raw[v] = std::move(*map);
            else errors[v] = map.error();
            progress.advance();
        });
        for (auto& e : errors)
            if (e) return *e;
    } else {
        std::vector<size_t> todo(views.size());
        for (size_t v = 0; v < views.size(); ++v) todo[v] = v;
        if (options.shard) todo = shardViews(views, *options.shard);
        // A rerun of a shard keeps the depth maps already written with the same key.
        std::vector<char> done(views.size(), 0);
        if (options.shard)
            for (size_t v : todo)
                done[v] = readDepthMapFile(depthMapPath(options.capture, views[v].visIndex), keys[v],
                                           views[v].grey.cols, views[v].grey.rows)
                              .ok();
        const size_t kept = size_t(std::count(done.begin(), done.end(), 1));
        if (kept > 0) logInfo("densify: {} of the shard's {} depth maps are already there: kept", kept, todo.size());
        std::vector<std::optional<Error>> errors(views.size());
        std::optional<Progress> progress;
        if (todo.size() > kept) progress.emplace("densify: plane sweep", todo.size() - kept, "views");
        tbb::parallel_for(size_t{0}, todo.size(), [&](size_t i) {
            const size_t v = todo[i];
            if (done[v]) return;
            raw[v] = sweepDepth(views, v, options.sweep);
            if (options.shard) {
                Status s = writeDepthMapFile(depthMapPath(options.capture, views[v].visIndex), keys[v], raw[v]);
                if (!s) errors[v] = s.error();
                raw[v] = {};  // on disk now: a shard holds one map per thread
            }
            progress->advance();
        });
        for (auto& e : errors)
            if (e) return *e;
    }
    summary.sweepSeconds = secondsSince(sweepStart);
    if (options.shard) {
        summary.shardViews = shardViews(views, *options.shard).size();
        summary.written = depthMapPath(options.capture, 0).parent_path();
        summary.seconds = secondsSince(start);
        return summary;
    }
    const std::vector<DepthMap> filtered = filterConsistent(views, raw, options.consistency);
    const FusionResult fused = fuseDepthMaps(views, filtered, options.consistency, options.fusion);
    summary.densePoints = fused.points.size();
    summary.denseObservations = fused.reprojectionErrors.size();
    summary.medianReprojectionError = median(fused.reprojectionErrors);

    const fs::path gtDepth = options.capture / "gt" / "depth";
    if (fs::is_directory(gtDepth)) {
        TESSERA_TRY(summary.rawAccuracy, compareWithGroundTruth(gtDepth, views, raw));
        TESSERA_TRY(summary.filteredAccuracy, compareWithGroundTruth(gtDepth, views, filtered));
    }

    summary.written = options.out.empty() ? options.capture / "dense" / "points.ply" : options.out;
    std::error_code ec;
    fs::create_directories(summary.written.parent_path(), ec);
    if (ec)
        return makeError("{}: cannot create folder: {}", summary.written.parent_path().string(),
                         ec.message());
    TESSERA_CHECK(writeDenseCloud(summary.written, fused.points));
    summary.seconds = secondsSince(start);
    return summary;
}

}  // namespace tessera::densify
