#include "densify/Densify.h"

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <map>

#include "colmap/ColmapModel.h"
#include "densify/DenseCloudWriter.h"
#include "pipeline/CaptureImport.h"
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

    const auto sweepStart = std::chrono::steady_clock::now();
    std::vector<DepthMap> raw(views.size());
    {
        Progress progress("densify: plane sweep", views.size(), "views");
        tbb::parallel_for(size_t{0}, views.size(), [&](size_t v) {
            raw[v] = sweepDepth(views, v, options.sweep);
            progress.advance();
        });
    }
    summary.sweepSeconds = secondsSince(sweepStart);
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
