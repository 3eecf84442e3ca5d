#pragma once
// Everything tessera-edit's panels show and change, without Vulkan: the open scene, the
// label document, the overlay settings, the hovered and pinned superpixels, the camera path
// being edited, the dialogs' messages. The window (EditorWindow.cpp) owns the GPU side.

#include <memory>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "tessera/editor/EditorScene.h"
#include "tessera/editor/LabelDocument.h"
#include "tessera/editor/Overlay.h"
#include "tessera/ibr/CameraPath.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/shell/FlyCamera.h"

namespace tessera::edit {

struct SuperpixelRef {
    uint32_t view = 0, superpixel = 0;
    bool operator==(const SuperpixelRef&) const = default;
};

// A click in the novel view and what it found.
struct NovelPick {
    Eigen::Vector2d pixel{0, 0};  // in the novel frame
    ibr::Camera camera;           // the novel view's camera then
    std::vector<uint32_t> views;  // the input views the renderer had used
    std::optional<SuperpixelRef> hit;
};

struct EditorState {
    std::unique_ptr<editor::EditorScene> scene;
    editor::LabelDocument doc;
    uint32_t currentView = 0;
    editor::OverlaySettings overlay;
    std::optional<SuperpixelRef> hovered, pinned;
    // Brush: left-drag over the input view paints brushLabel within brushRadius image pixels.
    bool brush = false;
    int brushLabel = 0;
    float brushRadius = 6;

    renderer::RenderSettings render{renderer::RenderMode::Selective, true, true};
    shell::FlyCamera fly;
    std::vector<ibr::CameraKeyframe> keyframes;
    int selectedKeyframe = -1;
    bool previewing = false;
    double previewTime = 0;
    std::string pathFile = "walkthrough.json";

    std::string openPath, savePath, exportPath;
    uint32_t exportView = 0;
    std::string error;       // shown in the error dialog, then cleared
    std::string status;      // the last action's result, in the status line
    bool confirmOverwrite = false;
    double rendererRefreshMs = 0;           // the last hand-over of labels to the renderer
    int rendererRefreshViews = 0;           // and how many views it changed
    std::optional<NovelPick> lastPick;

    // Opens a package: on failure the error dialog shows and the current scene stays.
    bool open(const std::string& path);
    // Writes the edited labels to `path` (refuses the open file unless `confirmed`).
    bool save(const std::string& path, bool confirmed);
    bool exportGltf(const std::string& path, uint32_t view);
    void fail(const std::string& message);

    // Camera path editing.
    void addKeyframe(const ibr::CameraKeyframe& pose);
    void moveKeyframe(const ibr::CameraKeyframe& pose);
    void deleteKeyframe();
    bool savePathFile();
    bool loadPathFile();
    std::optional<ibr::CameraPath> path() const;
};

}  // namespace tessera::edit
