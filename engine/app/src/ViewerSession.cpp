#include "tessera/app/ViewerSession.h"

#include <limits>

#include "SceneCameras.h"

namespace tessera::app {
namespace {

// While recording, a keyframe every half second (plus those the user adds).
constexpr double kRecordInterval = 0.5;

// Home: the first view of the default walkthrough; speed: the mean spacing of the views
// per second, so that crossing the capture takes a few seconds whatever its scale.
shell::FlyCamera homeCamera(const renderer::Renderer& renderer) {
    auto path = ibr::defaultPath(pathViews(renderer));
    if (!path) return shell::FlyCamera(ibr::CameraKeyframe{}, 1.0);
    const auto& k = path->keyframes();
    double spacing = 0;
    for (size_t i = 1; i < k.size(); ++i) spacing += (k[i].position - k[i - 1].position).norm();
    const double speed = k.size() > 1 && spacing > 0 ? spacing / static_cast<double>(k.size() - 1) : 1.0;
    return shell::FlyCamera(k.front(), speed);
}

}  // namespace

ViewerSession::ViewerSession(const renderer::Renderer& renderer, renderer::RenderSettings settings)
    : m_renderer(&renderer), m_fly(homeCamera(renderer)) {
    m_panel.settings = settings;
}

void ViewerSession::update(const shell::FlyInput& input, double seconds) {
    if (m_playing) {
        m_playTime += seconds;
        if (m_path.empty() || m_playTime > m_path.duration()) {
            m_playing = false;
            if (!m_path.empty()) m_fly.jumpTo(m_path.keyframes().back());
        }
        return;  // the path drives the camera
    }
    m_fly.update(input, seconds);
    if (m_recording) {
        m_recordTime += seconds;
        m_sinceKeyframe += seconds;
        if (m_sinceKeyframe >= kRecordInterval) addKeyframe();
    }
}

ibr::Camera ViewerSession::camera(int width, int height) const {
    if (m_playing && !m_path.empty()) return m_path.cameraAt(m_path.startTime() + m_playTime, width, height);
    return m_fly.camera(width, height);
}

void ViewerSession::jumpToNearestView() {
    const Eigen::Vector3d here = m_fly.pose().position;
    double best = std::numeric_limits<double>::infinity();
    for (const renderer::ViewInfo& v : m_renderer->views()) {
        const double d = (v.camera.centre() - here).squaredNorm();
        if (d < best) {
            best = d;
            m_fly.jumpTo(ibr::keyframeFromCamera(v.camera, 0));
            m_message = "at view " + v.name;
        }
    }
    m_playing = false;
}

void ViewerSession::toggleRecording() {
    m_recording = !m_recording;
    if (m_recording) {
        m_path = ibr::CameraPath();
        m_recordTime = 0;
        m_playing = false;
        addKeyframe();
        m_message = "recording";
    } else {
        m_message = "recorded " + std::to_string(m_path.keyframes().size()) + " keyframes";
    }
}

void ViewerSession::addKeyframe() {
    if (!m_recording) return;
    ibr::CameraKeyframe k = m_fly.pose();
    k.time = m_recordTime;
    // Two keyframes in one instant cannot be kept (times strictly increase): skip.
    if (!m_path.empty() && !(k.time > m_path.endTime())) return;
    if (m_path.append(k)) m_sinceKeyframe = 0;
}

Status ViewerSession::savePath(const std::string& file) const {
    if (m_path.empty()) return makeError("{}: nothing to save (record or load a path first)", file);
    return m_path.save(file);
}

Status ViewerSession::loadPath(const std::string& file) {
    TESSERA_TRY(m_path, ibr::CameraPath::load(file));
    m_recording = false;
    return {};
}

void ViewerSession::play() {
    if (m_path.empty()) {
        auto builtin = builtinPath(*m_renderer, "default");
        if (builtin) m_path = *builtin;
    }
    m_recording = false;
    m_playing = !m_path.empty();
    m_playTime = 0;
}

void ViewerSession::apply(const ui::PanelActions& a) {
    if (a.toggleRecording) toggleRecording();
    if (a.addKeyframe) addKeyframe();
    if (a.savePath) {
        const Status s = savePath(m_panel.pathFile);
        m_message = s ? "saved " + m_panel.pathFile : s.error().message;
    }
    if (a.loadPath) {
        const Status s = loadPath(m_panel.pathFile);
        m_message = s ? "loaded " + m_panel.pathFile : s.error().message;
    }
    if (a.playPath) play();
    if (a.stopPath) m_playing = false;
    if (a.jumpToNearestView) jumpToNearestView();
    if (a.resetCamera) reset();
}

void ViewerSession::describe(ui::PanelInput& input) const {
    input.cameraPosition = camera(2, 2).centre();
    input.moveSpeed = m_fly.speed();
    input.recording = m_recording;
    input.playing = m_playing;
    input.recordedKeyframes = m_path.keyframes().size();
    input.playTime = m_playTime;
    input.playDuration = m_path.duration();
    input.pathMessage = m_message;
}

}  // namespace tessera::app
