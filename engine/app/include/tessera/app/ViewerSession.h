#pragma once
// What the window's user controls between frames: the fly camera, the camera path being
// recorded or played, the panel's settings. Pure logic (no Vulkan, no window): tested alone.

#include <optional>
#include <string>

#include "tessera/ibr/CameraPath.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/shell/FlyCamera.h"
#include "tessera/ui/DebugPanel.h"

namespace tessera::app {

class ViewerSession {
public:
    ViewerSession(const renderer::Renderer& renderer, renderer::RenderSettings settings);

    // Advances recording and playback by `seconds` of wall time, then the camera.
    void update(const shell::FlyInput& input, double seconds);
    // Acts on what the panel reported.
    void apply(const ui::PanelActions& actions);

    ibr::Camera camera(int width, int height) const;
    ui::PanelState& panel() { return m_panel; }
    // Fills the path part of the panel's input.
    void describe(ui::PanelInput& input) const;
    const shell::FlyCamera& fly() const { return m_fly; }

    void jumpToNearestView();
    void reset() { m_fly.reset(); m_playing = false; }
    void toggleRecording();
    void addKeyframe();
    Status savePath(const std::string& file) const;
    Status loadPath(const std::string& file);
    void play();
    bool playing() const { return m_playing; }
    const ibr::CameraPath& path() const { return m_path; }

private:
    const renderer::Renderer* m_renderer;
    shell::FlyCamera m_fly;
    ui::PanelState m_panel;
    ibr::CameraPath m_path;  // recorded or loaded
    bool m_recording = false, m_playing = false;
    double m_recordTime = 0, m_sinceKeyframe = 0, m_playTime = 0;
    std::string m_message;
};

}  // namespace tessera::app
