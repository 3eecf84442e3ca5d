#include "PlayerCore.h"

#include <algorithm>
#include <cstring>

#include "tessera/format/ViewExposure.h"
#include "tessera/format/WebChunkGroups.h"
#include "tessera/frame/FrameUniforms.h"
#include "tessera/frame/WarpSolve.h"
#include "tessera/ibr/CameraPath.h"
#include "tessera/ibr/PackageCamera.h"
#include "WebJson.h"

namespace tessera::web {

namespace gpu = ::tessera::renderer::gpu;

// RendererOptions::coverageWeight's default: the view choice the Vulkan renderer makes.
constexpr double kCoverageWeight = 1.0;

Status PlayerCore::open(std::vector<std::byte> head, std::vector<std::byte> index) {
    if (m_reader) return makeError("{}: already open", m_name);
    TESSERA_TRY(auto reader, format::PackageReader::fromHead(std::move(head), std::nullopt, m_name));
    auto owned = std::make_unique<format::PackageReader>(std::move(reader));
    TESSERA_CHECK(owned->provideWebGroup(format::kWebIndexGroup, std::move(index)));
    // As SelectiveRenderer opens a package: every camera usable, the exposures, the chooser,
    // the held-out cameras.
    std::vector<std::string> names;
    std::vector<ibr::Camera> cameras;
    for (uint32_t v = 0; v < owned->viewCount(); ++v) {
        TESSERA_TRY(auto record, owned->camera(v));
        if (Status usable = ibr::checkCameraRecord(record); !usable)
            return usable.error().withContext(fmt::format("{}: view {} ({})", m_name, v, record.name));
        names.push_back(record.name);
        cameras.push_back(ibr::cameraFromRecord(record));
    }
    if (cameras.empty()) return makeError("{}: the package has no views", m_name);
    TESSERA_TRY(auto metadata, owned->metadata());
    TESSERA_TRY(auto exposures, format::viewExposures(metadata, cameras.size(), m_name));
    TESSERA_TRY(auto testCameras, frame::testCamerasOf(*owned));
    m_exposures.clear();
    for (const auto& e : exposures) m_exposures.push_back({e[0], e[1], e[2]});
    m_groupSizes = format::webGroupSizes(owned->entries(), owned->viewCount());
    m_chooser = std::make_unique<frame::ViewChooser>(*owned, cameras, kCoverageWeight);
    m_viewsPerFrame = std::min(m_chooser->defaultLayerCount(), frame::kMaxViewsPerFrame);
    m_names = std::move(names);
    m_cameras = std::move(cameras);
    m_testCameras = std::move(testCameras);
    m_views.assign(m_cameras.size(), nullptr);
    m_reader = std::move(owned);
    return {};
}

Status PlayerCore::checkView(int view) const {
    if (!m_reader) return makeError("{}: not open", m_name);
    if (view < 0 || view >= viewCount())
        return makeError("{}: view {} does not exist ({} views)", m_name, view, viewCount());
    return {};
}

Result<uint64_t> PlayerCore::viewGroupBytes(int view) const {
    TESSERA_CHECK(checkView(view));
    return m_groupSizes[size_t(view) + 1];
}

Result<ibr::Camera> PlayerCore::cameraOf(int view) const {
    TESSERA_CHECK(checkView(view));
    return m_cameras[size_t(view)];
}

Result<std::vector<ibr::Camera>> PlayerCore::walkthrough(int frames, int width, int height) const {
    if (!m_reader) return makeError("{}: not open", m_name);
    if (frames < 1) return makeError("{}: a walkthrough of {} frames", m_name, frames);
    if (width <= 0 || height <= 0) {
        width = m_cameras.front().width();
        height = m_cameras.front().height();
    }
    std::vector<ibr::PathView> views;
    for (size_t v = 0; v < m_cameras.size(); ++v) views.push_back({m_names[v], m_cameras[v]});
    TESSERA_TRY(auto path, ibr::defaultPath(std::move(views)));
    std::vector<ibr::Camera> out;
    for (int i = 0; i < frames; ++i)
        out.push_back(path.cameraAt(path.startTime() + path.duration() * i / std::max(1, frames - 1), width,
                                    height));
    return out;
}

std::vector<int> PlayerCore::wantedViews(const ibr::Camera& camera, int count) const {
    if (!m_chooser) return {};
    return m_chooser->rankAll(camera, std::clamp(count, 0, viewCount()));
}

Status PlayerCore::loadView(int view, std::vector<std::byte> bytes) {
    TESSERA_CHECK(checkView(view));
    const uint32_t group = uint32_t(view) + 1;
    TESSERA_CHECK(m_reader->provideWebGroup(group, std::move(bytes)));
    auto data = frame::loadViewData(*m_reader, uint32_t(view), nullptr, /*deviceWarp=*/false);
    // The decoded view holds all a frame reads: the stored bytes go either way.
    m_reader->dropWebGroup(group);
    if (!data.ok()) return data.error();
    m_views[size_t(view)] = std::move(data).value();
    return {};
}

void PlayerCore::dropView(int view) {
    if (checkView(view).ok()) m_views[size_t(view)].reset();
}

Result<const frame::ViewData*> PlayerCore::view(int view) const {
    TESSERA_CHECK(checkView(view));
    if (!m_views[size_t(view)]) return makeError("{}: view {} is not loaded", m_name, view);
    return m_views[size_t(view)].get();
}

Result<PlannedFrame> PlayerCore::planFrame(const ibr::Camera& requested, int width, int height,
                                           const frame::RenderSettings& settings,
                                           const std::vector<int>& resident) const {
    if (!m_reader) return makeError("{}: not open", m_name);
    if (width < 1 || height < 1 || width > int(format::kMaxImageSide) || height > int(format::kMaxImageSide))
        return makeError("{}: frame size {}x{} is not in 1..{}", m_name, width, height, format::kMaxImageSide);
    ibr::Camera camera = requested;
    if (camera.width() != width || camera.height() != height)
        camera = ibr::Camera(camera.intrinsics().scaled(width, height), camera.rotation(), camera.translation());
    // Ascending, as the renderer lists its resident views: ties in the ranking go the same way.
    std::vector<int> candidates;
    for (int v : resident) {
        TESSERA_CHECK(checkView(v));
        if (!m_views[size_t(v)]) return makeError("{}: view {} is not loaded", m_name, v);
        candidates.push_back(v);
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    PlannedFrame out;
    out.views = m_chooser->rank(camera, candidates, m_viewsPerFrame);
    std::vector<const frame::ViewData*> layers;
    std::vector<std::array<float, 3>> exposures;
    for (int v : out.views) {
        layers.push_back(m_views[size_t(v)].get());
        exposures.push_back(m_exposures[size_t(v)]);
    }
    const gpu::FrameUniforms uniforms = frame::frameUniforms(camera, uint32_t(width), uint32_t(height),
                                                             m_chooser->spacing(), settings, layers, exposures);
    out.uniforms.resize(sizeof(uniforms));
    std::memcpy(out.uniforms.data(), &uniforms, sizeof(uniforms));
    out.superpixelsDrawn = frame::planarSuperpixelsDrawn(layers, settings.mode);
    const size_t mode = size_t(settings.mode);
    for (const frame::ViewData* layer : layers) {
        out.warpFirst.push_back(uint32_t(out.warp.size()));
        out.superpixelsDrawn[2] += frame::solveWarps(*layer, layer->modes[mode].warps, camera, out.warp);
        out.warpCount.push_back(uint32_t(out.warp.size()) - out.warpFirst.back());
    }
    return out;
}

std::string PlayerCore::cameraJson(int view) const {
    if (!checkView(view).ok()) return "null";
    nlohmann::json json = cameraToJson(m_cameras[size_t(view)]);
    json["name"] = m_names[size_t(view)];
    return json.dump();
}

std::string PlayerCore::testCamerasJson() const {
    nlohmann::json list = nlohmann::json::array();
    for (const frame::TestCamera& t : m_testCameras)
        list.push_back({{"name", t.name}, {"image", t.image.generic_string()}, {"camera", cameraToJson(t.camera)}});
    return list.dump();
}

std::string PlayerCore::walkthroughJson(int frames, int width, int height) const {
    nlohmann::json list = nlohmann::json::array();
    if (auto cameras = walkthrough(frames, width, height); cameras.ok())
        for (const ibr::Camera& c : *cameras) list.push_back(cameraToJson(c));
    return list.dump();
}

std::string PlayerCore::wantedViewsJson(const std::string& camera, int count) const {
    auto parsed = cameraFromText(camera, "wantedViews: camera");
    if (!parsed.ok()) return "[]";
    return nlohmann::json(wantedViews(*parsed, count)).dump();
}

namespace {

Result<std::vector<int>> viewListOf(const std::string& text, std::string_view what) {
    const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded() || !json.is_array()) return makeError("{}: not a JSON array of views", what);
    std::vector<int> out;
    for (const nlohmann::json& v : json) {
        if (!v.is_number_integer()) return makeError("{}: {} is not a view index", what, v.dump());
        out.push_back(int(v.get<int64_t>()));
    }
    return out;
}

}  // namespace

Result<PlannedFrame> PlayerCore::planFrameJson(const std::string& camera, int width, int height,
                                               const std::string& settings, const std::string& resident) const {
    TESSERA_TRY(const auto parsedCamera, cameraFromText(camera, m_name + ": frame: camera"));
    TESSERA_TRY(const auto parsedSettings, settingsFromText(settings));
    TESSERA_TRY(const auto parsedResident, viewListOf(resident, m_name + ": frame: resident views"));
    return planFrame(parsedCamera, width, height, parsedSettings, parsedResident);
}

}  // namespace tessera::web
