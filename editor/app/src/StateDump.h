#pragma once
// tessera-edit --dump-state FILE (and a replay's "dump" events): what the editor shows and
// holds, as JSON, for tests driving the GUI — the hovered and pinned superpixels and what
// the inspector shows, every label that differs from the package's, the undo and redo
// depths, the keyframes, the status and error lines, the open dialog, the last novel-view
// pick (with the camera and views it used), the size the novel view was rendered at and the
// last hand-over of labels to the renderer.

#include <array>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "EditorState.h"
#include "tessera/renderer/Renderer.h"

namespace tessera::edit {

struct DumpContext {
    int frame = 0;
    const ibr::Camera* novelCamera = nullptr;  // the novel view's camera this frame
    std::array<int, renderer::kMaxViewsPerFrame> viewsUsed{-1, -1, -1, -1, -1, -1, -1, -1};
    // The size the novel view's last frame was rendered at and dynamic resolution's state
    // (off in every scripted run: the size is the novel camera's).
    int renderWidth = 0, renderHeight = 0;
    double resolutionScale = 1;
    bool dynamicResolution = false;
};

nlohmann::json stateJson(const EditorState& state, const DumpContext& context);
// Written atomically; errors name the file.
Status writeStateJson(const std::filesystem::path& file, const EditorState& state, const DumpContext& context);

nlohmann::json cameraJson(const ibr::Camera& camera);

}  // namespace tessera::edit
