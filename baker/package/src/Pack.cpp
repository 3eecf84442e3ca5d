#include "package/Pack.h"

// GCC 12 warns maybe-uninitialized inside libstdc++ when a ViewContent (optionals of
// vectors) is moved into the writer: a known false positive.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>

#include "tessera/core/FileIO.h"

namespace tessera::baker {
namespace fs = std::filesystem;

namespace {

// Impossible labels have log p = -inf; the package stores finite floats only.
float finiteLog(double v) {
    constexpr double kFloor = -1e30;
    if (!std::isfinite(v)) return static_cast<float>(v > 0 ? 1e30 : kFloor);
    return static_cast<float>(std::clamp(v, kFloor, 1e30));
}

std::array<float, 3> toFloat3(const Eigen::Vector3d& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

std::array<std::array<float, 3>, 4> quadCorners(const ibr::Quad& quad) {
    return {toFloat3(quad.corners[0]), toFloat3(quad.corners[1]), toFloat3(quad.corners[2]),
            toFloat3(quad.corners[3])};
}

format::CameraRecord cameraRecord(const std::string& name, const ibr::Camera& camera) {
    format::CameraRecord r;
    r.name = name;
    r.width = static_cast<uint32_t>(camera.width());
    r.height = static_cast<uint32_t>(camera.height());
    r.fx = camera.intrinsics().fx;
    r.fy = camera.intrinsics().fy;
    r.cx = camera.intrinsics().cx;
    r.cy = camera.intrinsics().cy;
    const Eigen::Quaterniond q = camera.quaternion().normalized();
    r.rotation = {q.w(), q.x(), q.y(), q.z()};
    r.translation = {camera.translation().x(), camera.translation().y(), camera.translation().z()};
    return r;
}

// The image as stored: the original file's bytes when the baked image is that file
// unchanged (no re-encoding loss), else re-encoded in the source's kind (JPEG q95 / PNG).
Result<format::ColourImage> colourImage(const InputView& view, const cv::Mat& image) {
    format::ColourImage out;
    out.width = static_cast<uint32_t>(image.cols);
    out.height = static_cast<uint32_t>(image.rows);
    std::string ext = view.imagePath.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    const bool jpeg = ext == ".jpg" || ext == ".jpeg";
    out.codec = jpeg ? format::ImageCodec::Jpeg : format::ImageCodec::Png;
    TESSERA_TRY(auto original, readFile(view.imagePath));
    cv::Mat decoded = cv::imdecode(cv::Mat(1, static_cast<int>(original.size()), CV_8U, original.data()),
                                   cv::IMREAD_COLOR);
    if ((jpeg || ext == ".png") && !decoded.empty() && decoded.size() == image.size() &&
        cv::norm(decoded, image, cv::NORM_INF) == 0) {
        out.bytes = std::move(original);
        return out;
    }
    std::vector<uchar> encoded;
    const std::vector<int> params = jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, 95}
                                         : std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 6};
    if (!cv::imencode(jpeg ? ".jpg" : ".png", image, encoded, params))
        return makeError("{}: cannot encode the baked image", view.imagePath.string());
    out.bytes.resize(encoded.size());
    std::memcpy(out.bytes.data(), encoded.data(), encoded.size());
    return out;
}

}  // namespace

Result<format::ViewContent> packView(const PackInput& input) {
    const InputView& view = *input.view;
    const SuperpixelResult& sp = *input.superpixels;
    const ViewGeometry& geometry = *input.geometry;
    const ViewSelection& selection = *input.selection;
    format::ViewContent content;
    content.camera = cameraRecord(view.name, view.camera);
    TESSERA_TRY(content.image, colourImage(view, input.image ? *input.image : view.image));

    format::LabelMap labelMap;
    labelMap.width = static_cast<uint32_t>(sp.labels.cols);
    labelMap.height = static_cast<uint32_t>(sp.labels.rows);
    labelMap.ids.resize(static_cast<size_t>(sp.labels.total()));
    for (int y = 0; y < sp.labels.rows; ++y)
        for (int x = 0; x < sp.labels.cols; ++x)
            labelMap.ids[static_cast<size_t>(y) * labelMap.width + static_cast<size_t>(x)] =
                static_cast<uint32_t>(sp.labels.at<int32_t>(y, x));
    content.labelMap = std::move(labelMap);

    std::vector<format::SuperpixelRecord> records;
    std::vector<uint8_t> labels;
    std::vector<format::DepthSample> samples;
    format::WarpMeshes meshes;
    format::DepthMeshes depthMeshes;
    for (size_t i = 0; i < sp.superpixels.size(); ++i) {
        const Superpixel& s = sp.superpixels[i];
        const SuperpixelGeometry& g = geometry.superpixels[i];
        const SuperpixelSamples& ss = geometry.samples[i];
        const SuperpixelDecision& d = selection.decisions[i];
        format::SuperpixelRecord r{};
        r.id = static_cast<uint32_t>(i);
        r.x0 = s.x0;
        r.y0 = s.y0;
        r.x1 = s.x1;
        r.y1 = s.y1;
        r.pixelCount = static_cast<uint32_t>(s.pixelCount);
        r.flags = (g.hasPlane ? format::kSuperpixelHasPlane : 0) |
                  (g.syntheticDepth ? format::kSuperpixelSyntheticDepth : 0) |
                  (g.sky ? format::kSuperpixelSky : 0) | (g.hasDepth ? 0 : format::kSuperpixelNoDepth);
        r.realSamples = static_cast<uint32_t>(ss.realCount);
        r.syntheticSamples = static_cast<uint32_t>(ss.samples.size()) - r.realSamples;
        r.targetViewsEvaluated = static_cast<uint32_t>(d.targets);
        r.fplanDepth = g.hasDepth ? static_cast<float>(g.fplanDepth) : 0.0f;
        if (g.hasDepth) r.fplanQuad = quadCorners(g.fplanQuad);
        if (g.hasPlane) {
            r.planPlane = {static_cast<float>(g.plane.normal.x()), static_cast<float>(g.plane.normal.y()),
                           static_cast<float>(g.plane.normal.z()), static_cast<float>(g.plane.d)};
            r.planQuad = quadCorners(g.planQuad);
            r.planInlierRatio = static_cast<float>(g.inlierRatio);
        }
        static_assert(kLabelCount == format::kLabelCount, "the baker's labels are the package's");
        for (size_t l = 0; l < format::kLabelCount; ++l) {
            r.likelihood[l] = {finiteLog(d.logGeom[l]), finiteLog(d.logPhoto[l]), finiteLog(d.logPosterior[l])};
            r.photoError[l] = format::encodePhotoError(d.photoError[l]);
        }
        records.push_back(r);
        labels.push_back(static_cast<uint8_t>(d.label));

        for (const auto& sample : ss.samples) {
            format::DepthSample out{};
            out.x = static_cast<float>(sample.pixel.x());
            out.y = static_cast<float>(sample.pixel.y());
            out.depth = static_cast<float>(sample.depth);
            out.superpixel = static_cast<uint32_t>(i);
            out.flags = sample.synthetic ? format::kDepthSampleSynthetic : 0;
            out.pointId = sample.synthetic ? format::kNoPointId : sample.pointId;
            if (out.depth > 0 && std::isfinite(out.depth)) samples.push_back(out);
        }
        if (g.warp && !g.mesh.triangles.empty()) {
            format::WarpMeshRange range{};
            range.superpixel = static_cast<uint32_t>(i);
            range.firstVertex = static_cast<uint32_t>(meshes.vertices.size());
            range.vertexCount = static_cast<uint32_t>(g.mesh.vertices.size());
            range.firstTriangle = static_cast<uint32_t>(meshes.triangles.size());
            range.triangleCount = static_cast<uint32_t>(g.mesh.triangles.size());
            for (const auto& v : g.mesh.vertices)
                meshes.vertices.push_back({static_cast<float>(v.x()), static_cast<float>(v.y())});
            for (const auto& t : g.mesh.triangles)
                meshes.triangles.push_back({t[0] + range.firstVertex, t[1] + range.firstVertex,
                                            t[2] + range.firstVertex});
            meshes.ranges.push_back(range);
        }
        // Every grid, whatever the label: mesh mode and the editor may draw any of them.
        if (g.depthGrid) {
            const ibr::DepthGrid& grid = *g.depthGrid;
            depthMeshes.cellSize = static_cast<float>(grid.cellSize);
            depthMeshes.meshes.push_back({static_cast<uint32_t>(i), static_cast<int32_t>(grid.origin.x()),
                                          static_cast<int32_t>(grid.origin.y()), static_cast<uint32_t>(grid.cols),
                                          static_cast<uint32_t>(grid.rows),
                                          static_cast<uint32_t>(depthMeshes.depths.size())});
            for (double z : grid.depth) depthMeshes.depths.push_back(static_cast<float>(z));
        }
    }
    std::vector<format::LikelihoodTerm> terms;
    terms.reserve(selection.terms.size());
    for (const auto& t : selection.terms) {
        format::LikelihoodTerm out{};
        out.superpixel = t.superpixel;
        out.targetView = t.targetView;
        for (size_t l = 0; l < format::kLabelCount; ++l) {
            out.logGeom[l] = finiteLog(t.logGeom[l]);
            out.logPhoto[l] = finiteLog(t.logPhoto[l]);
        }
        terms.push_back(out);
    }
    content.superpixels = std::move(records);
    content.labels = std::move(labels);
    content.depthSamples = std::move(samples);
    content.warpMeshes = std::move(meshes);
    content.likelihoodTerms = std::move(terms);
    // Always written (empty without grids, e.g. --no-mesh): the stream's TOC size is fixed.
    if (depthMeshes.meshes.empty()) depthMeshes.cellSize = 1.0f;
    content.depthMeshes = std::move(depthMeshes);
    return content;
}

nlohmann::json packageMetadata(const Capture& capture, const nlohmann::json& options) {
    nlohmann::json meta;
    meta["generator"] = "tessera-bake " TESSERA_VERSION;
    meta["source"] = fs::absolute(capture.root).lexically_normal().string();
    meta["options"] = options;
    meta["views"] = nlohmann::json::array();
    for (const auto& v : capture.views) meta["views"].push_back(v.name);
    meta["points"] = capture.pointCount;
    meta["ground_truth"] = capture.hasGroundTruth;
    nlohmann::json tests = nlohmann::json::array();
    for (const auto& h : capture.heldOut) {
        const auto& k = h.camera.intrinsics();
        const Eigen::Quaterniond q = h.camera.quaternion().normalized();
        tests.push_back({{"name", h.name},
                         {"image", h.imagePath.string()},
                         {"width", k.width},
                         {"height", k.height},
                         {"fx", k.fx},
                         {"fy", k.fy},
                         {"cx", k.cx},
                         {"cy", k.cy},
                         {"rotation", {q.w(), q.x(), q.y(), q.z()}},
                         {"translation",
                          {h.camera.translation().x(), h.camera.translation().y(), h.camera.translation().z()}}});
        // A photo taken through a lens with distortion: the evaluation resamples the render
        // of the pinhole camera above onto the photo's own pixels with it.
        if (!h.lens.isPinhole())
            tests.back()["lens"] = {{"model", std::string(ibr::lensModelName(h.lens.model))},
                                    {"coefficients", h.lens.coefficients},
                                    {"width", h.photo.width},
                                    {"height", h.photo.height},
                                    {"fx", h.photo.fx},
                                    {"fy", h.photo.fy},
                                    {"cx", h.photo.cx},
                                    {"cy", h.photo.cy}};
    }
    meta["test_cameras"] = tests;
    // The runtime's blend divides it out (bake/Exposure.h); in view order.
    if (!capture.exposure.empty()) meta["exposure"] = capture.exposure;
    return meta;
}

Result<uint64_t> writePackage(const fs::path& path, const Capture& capture,
                              std::span<const PackInput> views, const nlohmann::json& options) {
    format::PackageWriter writer;
    writer.setMetadata(packageMetadata(capture, options));
    format::LabelStatistics statistics;
    for (size_t v = 0; v < views.size(); ++v) {
        TESSERA_TRY(auto content, packView(views[v]));
        format::ViewLabelCounts counts{};
        counts.view = static_cast<uint32_t>(v);
        for (uint8_t l : *content.labels) ++counts.counts[l];
        statistics.push_back(counts);
        writer.addView(std::move(content));
    }
    writer.setLabelStatistics(std::move(statistics));
    TESSERA_TRY(auto bytes, writer.serialize());
    TESSERA_CHECK(writeFileAtomic(path, bytes));
    return static_cast<uint64_t>(bytes.size());
}

}  // namespace tessera::baker

