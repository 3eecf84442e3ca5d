#include "Replay.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace tessera::edit {
namespace {

constexpr int kTargetWaitFrames = 60;

}  // namespace

std::optional<Eigen::Vector2d> ReplayPlayer::resolve(const ReplayTarget& t, const ScreenTargets& targets) const {
    switch (t.kind) {
        case ReplayTarget::Kind::Screen: return t.point;
        case ReplayTarget::Kind::Widget: {
            // Only once it has stayed put for a frame: a window placed or auto-sized in its
            // first frame (a popup) is drawn, and takes input, where it is from the second.
            const auto it = targets.widgets.find(t.name);
            const auto was = m_previous.widgets.find(t.name);
            if (it == targets.widgets.end() || was == m_previous.widgets.end()) return std::nullopt;
            const ScreenRect& r = it->second;
            const ScreenRect& p = was->second;
            if (r.x0 != p.x0 || r.y0 != p.y0 || r.x1 != p.x1 || r.y1 != p.y1) return std::nullopt;
            return Eigen::Vector2d((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2);
        }
        case ReplayTarget::Kind::Image: {
            const auto it = targets.images.find(t.name);
            if (it == targets.images.end() || it->second.width <= 0 || it->second.height <= 0) return std::nullopt;
            const ScreenTargets::Image& im = it->second;
            // The centre of the pixel, on the displayed image.
            const double sx = (im.rect.x1 - im.rect.x0) / im.width, sy = (im.rect.y1 - im.rect.y0) / im.height;
            return Eigen::Vector2d(im.rect.x0 + (t.point.x() + 0.5) * sx, im.rect.y0 + (t.point.y() + 0.5) * sy);
        }
    }
    return std::nullopt;
}

void ReplayPlayer::apply() {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(float(m_mouse.x()), float(m_mouse.y()));
    for (int b = 0; b < 2; ++b) io.MouseDown[b] = m_buttons[b];
    io.KeyCtrl = m_ctrl;
    io.KeyShift = m_shift;
    io.KeyAlt = m_alt;
}

Result<ReplayRequests> ReplayPlayer::step(int frame, const ScreenTargets& targets) {
    Result<ReplayRequests> result = play(frame, targets);
    m_previous = targets;
    return result;
}

Result<ReplayRequests> ReplayPlayer::play(int frame, const ScreenTargets& targets) {
    ReplayRequests requests;
    ImGuiIO& io = ImGui::GetIO();
    if (m_next >= m_events.size() || m_events[m_next].frame > frame) {
        apply();
        return requests;
    }
    const ReplayEvent& e = m_events[m_next];
    bool done = true;
    // Aims the mouse at a target; false while it is not on screen (then the event waits).
    const auto aim = [&](const ReplayTarget& t) -> Result<bool> {
        const auto p = resolve(t, targets);
        if (!p) {
            if (++m_waited > kTargetWaitFrames)
                return makeError("replay: event {}: '{}' was not on screen for {} frames", m_next, t.name, kTargetWaitFrames);
            return false;
        }
        m_waited = 0;
        m_mouse = *p;
        return true;
    };
    switch (e.kind) {
        case ReplayEvent::Kind::Move: {
            TESSERA_TRY(done, aim(e.target));
            break;
        }
        case ReplayEvent::Kind::Click:
            // Moved there and pressed in one frame (ImGui finds what is hovered from this
            // frame's position), released in the next.
            if (m_substep == 0) {
                TESSERA_TRY(const bool aimed, aim(e.target));
                if (!aimed) {
                    done = false;
                    break;
                }
            }
            m_buttons[e.button] = m_substep == 0;
            done = m_substep == 1;
            break;
        case ReplayEvent::Kind::Drag:
            if (m_substep == 0) {
                TESSERA_TRY(const bool aimed, aim(e.target));
                if (!aimed) {
                    done = false;
                    break;
                }
                m_buttons[0] = true;
            } else if (m_substep <= e.steps) {
                const auto from = resolve(e.target, targets), to = resolve(e.to, targets);
                if (from && to) m_mouse = *from + (*to - *from) * (double(m_substep) / e.steps);
            } else {
                m_buttons[0] = false;
            }
            done = m_substep == e.steps + 1;
            break;
        case ReplayEvent::Kind::Down:
        case ReplayEvent::Kind::Up: m_buttons[e.button] = e.kind == ReplayEvent::Kind::Down; break;
        case ReplayEvent::Kind::Key: {
            const bool down = m_substep < e.frames;
            io.KeysDown[e.key] = down;
            io.KeysDown[GLFW_KEY_LEFT_CONTROL] = down && e.ctrl;
            io.KeysDown[GLFW_KEY_LEFT_SHIFT] = down && e.shift;
            io.KeysDown[GLFW_KEY_LEFT_ALT] = down && e.alt;
            m_ctrl = down && e.ctrl;
            m_shift = down && e.shift;
            m_alt = down && e.alt;
            done = !down;  // a frame with the key released ends it
            break;
        }
        case ReplayEvent::Kind::Text: io.AddInputCharactersUTF8(e.text.c_str()); break;
        case ReplayEvent::Kind::Wait: done = m_substep + 1 >= e.frames; break;
        case ReplayEvent::Kind::Screenshot: requests.screenshot = e.text; break;
        case ReplayEvent::Kind::Dump: requests.dump = e.text; break;
    }
    apply();
    if (m_waited == 0) ++m_substep;
    if (done) {
        ++m_next;
        m_substep = 0;
        // A dump right after an event sees the state the event left, in its last frame. (A
        // screenshot takes a frame of its own: widgets drawn before the one that took the
        // input show the state before it until the next frame.)
        for (; m_next < m_events.size() && m_events[m_next].frame <= frame; ++m_next) {
            const ReplayEvent& after = m_events[m_next];
            if (after.kind != ReplayEvent::Kind::Dump || !requests.dump.empty()) break;
            requests.dump = after.text;
        }
    }
    return requests;
}

}  // namespace tessera::edit
