#pragma once
// The web player's core: a package read sparsely (head, index, then one file per view as the
// page fetches them, format/WebChunkGroups.h), its views decoded for drawing and each frame
// planned exactly as the Vulkan renderer plans it (engine/frame: the view choice, the uniform
// block, the CPU SWARP solve). No JavaScript types here: Bindings.cpp converts.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/format/PackageReader.h"
#include "tessera/frame/RenderSettings.h"
#include "tessera/frame/TestCamera.h"
#include "tessera/frame/ViewChooser.h"
#include "tessera/frame/ViewData.h"
#include "tessera/frame/WarpVertex.h"

namespace tessera::web {

struct PlannedFrame {
    std::vector<int> views;                 // the chosen views, one per layer
    std::vector<std::byte> uniforms;        // gpu::FrameUniforms, std140
    std::vector<frame::WarpVertex> warp;    // every layer's warped triangles
    std::vector<uint32_t> warpFirst, warpCount;  // per layer, in vertices
    std::array<uint32_t, 4> superpixelsDrawn{};  // per label FPLAN, PLAN, SWARP, MESH
};

class PlayerCore {
public:
    explicit PlayerCore(std::string name) : m_name(std::move(name)) {}

    // head.bin and index.bin: the views' cameras, the metadata, the held-out cameras.
    Status open(std::vector<std::byte> head, std::vector<std::byte> index);
    bool isOpen() const { return m_reader != nullptr; }
    const std::string& name() const { return m_name; }

    int viewCount() const { return int(m_cameras.size()); }
    int viewsPerFrame() const { return m_viewsPerFrame; }
    Result<uint64_t> viewGroupBytes(int view) const;
    Result<ibr::Camera> cameraOf(int view) const;
    const std::vector<std::string>& viewNames() const { return m_names; }
    const std::vector<frame::TestCamera>& testCameras() const { return m_testCameras; }
    // The default walkthrough (tessera-view's: ibr::defaultPath through the views), `frames`
    // cameras evenly along it at width x height.
    Result<std::vector<ibr::Camera>> walkthrough(int frames, int width, int height) const;
    // rankAll: the views a camera wants, nearest first.
    std::vector<int> wantedViews(const ibr::Camera& camera, int count) const;

    // view-N.bin: decodes the view (the CPU warp solve's data only) and lets its bytes go.
    Status loadView(int view, std::vector<std::byte> bytes);
    void dropView(int view);
    // The decoded view, or an error naming it when it is not loaded.
    Result<const frame::ViewData*> view(int view) const;

    // One frame of `camera` at width x height, drawing the best of `resident` (loaded views).
    Result<PlannedFrame> planFrame(const ibr::Camera& camera, int width, int height,
                                   const frame::RenderSettings& settings,
                                   const std::vector<int>& resident) const;

    // The same as JSON text, as the JavaScript API gives it (WebJson.h's camera form).
    std::string cameraJson(int view) const;      // with "name"; "null" for no such view
    std::string testCamerasJson() const;         // [{name, image, camera}]
    std::string walkthroughJson(int frames, int width, int height) const;  // [camera...]
    std::string wantedViewsJson(const std::string& camera, int count) const;  // [views]
    Result<PlannedFrame> planFrameJson(const std::string& camera, int width, int height,
                                       const std::string& settings, const std::string& resident) const;

private:
    Status checkView(int view) const;

    std::string m_name;
    std::unique_ptr<format::PackageReader> m_reader;  // the chooser points at it
    std::vector<std::string> m_names;
    std::vector<ibr::Camera> m_cameras;
    std::vector<std::array<float, 3>> m_exposures;
    std::vector<uint64_t> m_groupSizes;
    std::unique_ptr<frame::ViewChooser> m_chooser;
    int m_viewsPerFrame = 4;
    std::vector<frame::TestCamera> m_testCameras;
    std::vector<std::shared_ptr<frame::ViewData>> m_views;
};

}  // namespace tessera::web
