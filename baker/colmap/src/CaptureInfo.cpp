#include "colmap/CaptureInfo.h"

#include <fmt/format.h>

#include <iterator>
#include <system_error>

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

// Regular, non-hidden files below dir (recursively); 0 when dir is absent.
Result<size_t> countFiles(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return size_t{0};
    size_t count = 0;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
        if (it->is_regular_file(ec) && it->path().filename().string().front() != '.') ++count;
    }
    if (ec) return makeError("{}: cannot list: {}", dir.string(), ec.message());
    return count;
}

Result<GroundTruthInfo> inspectGroundTruth(const fs::path& gt) {
    GroundTruthInfo info;
    std::error_code ec;
    if (!fs::is_directory(gt, ec)) return info;
    info.present = true;
    if (fs::exists(gt / "sparse", ec)) {
        TESSERA_TRY(Model model, readModel(gt / "sparse"));
        info.hasModel = true;
        info.testCameras = model.images.size();
    }
    TESSERA_TRY(info.imageFiles, countFiles(gt / "images"));
    for (const auto& entry : fs::directory_iterator(gt, ec)) {
        if (entry.is_directory(ec) && entry.path().filename().string().starts_with("depth")) {
            TESSERA_TRY(size_t depth, countFiles(entry.path()));
            info.depthMaps += depth;
        }
    }
    if (ec) return makeError("{}: cannot list: {}", gt.string(), ec.message());
    return info;
}

}  // namespace

Result<CaptureInfo> inspectCapture(const fs::path& capture) {
    std::error_code ec;
    if (!fs::is_directory(capture, ec))
        return makeError("{}: not a folder (a capture holds images/ and sparse/)",
                         capture.string());
    CaptureInfo info;
    info.root = capture;
    const fs::path images = capture / "images";
    if (!fs::is_directory(images, ec))
        return makeError("{}: missing images folder", images.string());
    const fs::path sparse = capture / "sparse";
    if (!fs::is_directory(sparse, ec))
        return makeError("{}: missing model folder", sparse.string());
    TESSERA_TRY(info.format, detectModel(sparse, info.modelDir));
    TESSERA_TRY(info.model, info.format == ModelFormat::Text ? readTextModel(info.modelDir)
                                                             : readBinaryModel(info.modelDir));
    info.stats = computeModelStats(info.model);
    TESSERA_TRY(info.imageFiles, countFiles(images));
    for (const auto& [id, image] : info.model.images)
        if (!fs::is_regular_file(images / image.name, ec)) ++info.registeredWithoutFile;
    TESSERA_TRY(info.groundTruth, inspectGroundTruth(capture / "gt"));
    return info;
}

std::string captureInfoText(const CaptureInfo& info) {
    const ModelStats& s = info.stats;
    std::string out;
    auto it = std::back_inserter(out);
    fmt::format_to(it, "capture: {}\n", info.root.string());
    fmt::format_to(it, "model: {} ({})\n", info.modelDir.string(),
                   info.format == ModelFormat::Text ? "text" : "binary");
    fmt::format_to(it, "images: {} files, {} registered ({} without a file)\n", info.imageFiles,
                   s.images, info.registeredWithoutFile);
    fmt::format_to(it, "cameras: {}\n", s.cameras);
    for (const auto& [id, camera] : info.model.cameras) {
        fmt::format_to(it, "  camera {}: {} {}x{} params", id, cameraModelName(camera.model),
                       camera.width, camera.height);
        for (double p : camera.params) fmt::format_to(it, " {}", p);
        out += '\n';
    }
    fmt::format_to(it, "points: {}\n", s.points);
    fmt::format_to(it, "observations: {} (mean track length {:.3f}; {} unmatched keypoints)\n",
                   s.observations, s.meanTrackLength, s.unmatchedKeypoints);
    fmt::format_to(it,
                   "reprojection error: mean {:.3f} px, median {:.3f} px, max {:.3f} px "
                   "(recomputed from the poses); stored mean {:.3f} px\n",
                   s.meanReprojectionError, s.medianReprojectionError, s.maxReprojectionError,
                   s.meanStoredError);
    if (s.behindCamera > 0)
        fmt::format_to(it, "warning: {} observations of points behind their camera\n",
                       s.behindCamera);
    fmt::format_to(it, "observations per image: min {} / mean {:.1f} / max {}\n",
                   s.minObservationsPerImage, s.meanObservationsPerImage,
                   s.maxObservationsPerImage);
    const GroundTruthInfo& gt = info.groundTruth;
    if (!gt.present) {
        out += "gt: absent\n";
    } else {
        fmt::format_to(it, "gt: present: {} test cameras{}, {} images, {} depth maps\n",
                       gt.testCameras, gt.hasModel ? " (gt/sparse)" : " (no gt/sparse)",
                       gt.imageFiles, gt.depthMaps);
    }
    return out;
}

nlohmann::json captureInfoJson(const CaptureInfo& info) {
    const ModelStats& s = info.stats;
    nlohmann::json cameras = nlohmann::json::array();
    for (const auto& [id, camera] : info.model.cameras)
        cameras.push_back({{"id", id},
                           {"model", std::string(cameraModelName(camera.model))},
                           {"width", camera.width},
                           {"height", camera.height},
                           {"params", camera.params}});
    const GroundTruthInfo& gt = info.groundTruth;
    return {
        {"capture", info.root.string()},
        {"model",
         {{"path", info.modelDir.string()},
          {"format", info.format == ModelFormat::Text ? "text" : "binary"}}},
        {"images",
         {{"files", info.imageFiles},
          {"registered", s.images},
          {"registeredWithoutFile", info.registeredWithoutFile}}},
        {"cameras", cameras},
        {"points", s.points},
        {"observations", s.observations},
        {"unmatchedKeypoints", s.unmatchedKeypoints},
        {"meanTrackLength", s.meanTrackLength},
        {"reprojectionError",
         {{"mean", s.meanReprojectionError},
          {"median", s.medianReprojectionError},
          {"max", s.maxReprojectionError},
          {"storedMean", s.meanStoredError},
          {"behindCamera", s.behindCamera}}},
        {"observationsPerImage",
         {{"min", s.minObservationsPerImage},
          {"mean", s.meanObservationsPerImage},
          {"max", s.maxObservationsPerImage}}},
        {"gt",
         {{"present", gt.present},
          {"hasModel", gt.hasModel},
          {"testCameras", gt.testCameras},
          {"images", gt.imageFiles},
          {"depthMaps", gt.depthMaps}}},
    };
}

}  // namespace tessera::colmap
