#pragma once
// The viewer's debug panel: FPS and frame-time graph, time
// per pass, superpixels drawn per label, the views in use, streaming state, the mode switch,
// the label-tint toggle, the camera position and the camera-path controls. The panel only
// shows state and reports what the user asked for; the viewer acts on it.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "tessera/renderer/Renderer.h"
#include "tessera/ui/FrameTimeGraph.h"

namespace tessera::ui {

// What the panel shows this frame.
struct PanelInput {
    const FrameTimeGraph* frameTimes = nullptr;
    renderer::FrameStats stats;
    const std::vector<renderer::ViewInfo>* views = nullptr;
    std::vector<std::string> failedViews;
    uint64_t gpuBudgetBytes = 0;
    double uiCpuMs = 0;  // building and recording the previous frame's UI
    double hostCpuMs = -1;  // the render thread's CPU time for the previous frame (-1: unknown)
    Eigen::Vector3d cameraPosition = Eigen::Vector3d::Zero();
    double moveSpeed = 1;
    // Dynamic resolution: the scale of this frame (1: the window's size), the rate it holds.
    double resolutionScale = 1;
    bool dynamicResolution = false;
    bool refining = false;  // the camera stopped: refining to full resolution
    double targetFps = 0;
    int renderWidth = 0, renderHeight = 0;
    // Camera path state.
    bool recording = false;
    bool playing = false;
    size_t recordedKeyframes = 0;
    double playTime = 0, playDuration = 0;
    std::string pathMessage;  // the last path action's result ("saved ...", an error)
};

// What the panel edits in place: the render settings and the path file name.
struct PanelState {
    renderer::RenderSettings settings;
    std::string pathFile = "walkthrough.json";
};

// What the user clicked this frame.
struct PanelActions {
    bool toggleRecording = false;
    bool addKeyframe = false;
    bool savePath = false;
    bool loadPath = false;
    bool playPath = false;
    bool stopPath = false;
    bool jumpToNearestView = false;
    bool resetCamera = false;
};

// Draws the panel as an ImGui window at the top left (inside an ImGui frame).
PanelActions drawDebugPanel(const PanelInput& input, PanelState& state);

}  // namespace tessera::ui
