#include "Replay.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

#include "tessera/core/FileIO.h"

namespace tessera::edit {
namespace {

constexpr int kTargetWaitFrames = 60;

using Json = nlohmann::json;

Result<ReplayTarget> parseTarget(const Json& j, const std::string& where) {
    ReplayTarget t;
    if (j.contains("widget")) {
        t.kind = ReplayTarget::Kind::Widget;
        t.name = j.at("widget").get<std::string>();
    } else if (j.contains("panel")) {
        t.kind = ReplayTarget::Kind::Image;
        t.name = j.at("panel").get<std::string>();
        if (t.name != "overlay" && t.name != "novel")
            return makeError("{}: panel '{}' shows no image (overlay or novel)", where, t.name);
        const auto& p = j.at("image_px");
        t.point = {p.at(0).get<double>(), p.at(1).get<double>()};
    } else if (j.contains("screen")) {
        const auto& p = j.at("screen");
        t.point = {p.at(0).get<double>(), p.at(1).get<double>()};
    } else {
        return makeError("{}: a target needs \"widget\", \"panel\" + \"image_px\" or \"screen\"", where);
    }
    return t;
}

Result<int> parseButton(const Json& j, const std::string& where) {
    const std::string b = j.get<std::string>();
    if (b == "left") return 0;
    if (b == "right") return 1;
    return makeError("{}: unknown button '{}' (left, right)", where, b);
}

// "ctrl+shift+z" -> modifiers and a GLFW key code.
Status parseKey(const std::string& text, ReplayEvent& e, const std::string& where) {
    std::string rest = text;
    for (;;) {
        const auto plus = rest.find('+');
        if (plus == std::string::npos || plus + 1 == rest.size()) break;
        const std::string mod = rest.substr(0, plus);
        if (mod == "ctrl") e.ctrl = true;
        else if (mod == "shift") e.shift = true;
        else if (mod == "alt") e.alt = true;
        else return makeError("{}: unknown modifier '{}' in key '{}'", where, mod, text);
        rest = rest.substr(plus + 1);
    }
    static const std::map<std::string, int> named{
        {"enter", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE}, {"tab", GLFW_KEY_TAB},
        {"backspace", GLFW_KEY_BACKSPACE}, {"delete", GLFW_KEY_DELETE}, {"left", GLFW_KEY_LEFT},
        {"right", GLFW_KEY_RIGHT},   {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},
        {"home", GLFW_KEY_HOME},     {"end", GLFW_KEY_END},       {"space", GLFW_KEY_SPACE}};
    if (rest.size() == 1 && std::isalpha(static_cast<unsigned char>(rest[0])))
        e.key = GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(rest[0])) - 'a');
    else if (rest.size() == 1 && std::isdigit(static_cast<unsigned char>(rest[0])))
        e.key = GLFW_KEY_0 + (rest[0] - '0');
    else if (auto it = named.find(rest); it != named.end())
        e.key = it->second;
    else
        return makeError("{}: unknown key '{}'", where, text);
    return {};
}

Result<ReplayEvent> parseEvent(const Json& j, const std::string& where) {
    if (!j.is_object()) return makeError("{}: not an object", where);
    ReplayEvent e;
    e.frame = j.value("frame", -1);
    if (j.contains("move")) {
        e.kind = ReplayEvent::Kind::Move;
        TESSERA_TRY(e.target, parseTarget(j.at("move"), where));
    } else if (j.contains("click")) {
        e.kind = ReplayEvent::Kind::Click;
        TESSERA_TRY(e.target, parseTarget(j.at("click"), where));
        if (j.contains("button")) {
            TESSERA_TRY(e.button, parseButton(j.at("button"), where));
        }
    } else if (j.contains("drag")) {
        e.kind = ReplayEvent::Kind::Drag;
        const Json& d = j.at("drag");
        TESSERA_TRY(e.target, parseTarget(d.at("from"), where));
        TESSERA_TRY(e.to, parseTarget(d.at("to"), where));
        e.steps = std::clamp(d.value("steps", 8), 1, 1000);
        if (e.target.kind != e.to.kind || e.target.name != e.to.name)
            return makeError("{}: a drag starts and ends on the same kind of target", where);
    } else if (j.contains("down") || j.contains("up")) {
        e.kind = j.contains("down") ? ReplayEvent::Kind::Down : ReplayEvent::Kind::Up;
        TESSERA_TRY(e.button, parseButton(j.contains("down") ? j.at("down") : j.at("up"), where));
    } else if (j.contains("key")) {
        e.kind = ReplayEvent::Kind::Key;
        TESSERA_CHECK(parseKey(j.at("key").get<std::string>(), e, where));
        e.frames = std::clamp(j.value("hold", 1), 1, 10000);
    } else if (j.contains("text")) {
        e.kind = ReplayEvent::Kind::Text;
        e.text = j.at("text").get<std::string>();
    } else if (j.contains("wait")) {
        e.kind = ReplayEvent::Kind::Wait;
        e.frames = std::clamp(j.at("wait").get<int>(), 1, 100000);
    } else if (j.contains("screenshot")) {
        e.kind = ReplayEvent::Kind::Screenshot;
        e.text = j.at("screenshot").get<std::string>();
    } else if (j.contains("dump")) {
        e.kind = ReplayEvent::Kind::Dump;
        e.text = j.at("dump").get<std::string>();
    } else {
        return makeError("{}: no action (move, click, drag, down, up, key, text, wait, screenshot, dump)", where);
    }
    return e;
}

}  // namespace

Result<std::vector<ReplayEvent>> loadReplay(const std::filesystem::path& file) {
    TESSERA_TRY(const auto bytes, readFile(file));
    Json j;
    try {
        j = Json::parse(reinterpret_cast<const char*>(bytes.data()), reinterpret_cast<const char*>(bytes.data()) + bytes.size());
    } catch (const std::exception& e) {
        return makeError("{}: not JSON: {}", file.string(), e.what());
    }
    const Json* list = j.is_array() ? &j : (j.is_object() && j.contains("events") ? &j.at("events") : nullptr);
    if (!list || !list->is_array()) return makeError("{}: expected {{\"events\": [...]}}", file.string());
    std::vector<ReplayEvent> events;
    for (size_t i = 0; i < list->size(); ++i) {
        const std::string where = fmt::format("{}: event {}", file.string(), i);
        try {
            TESSERA_TRY(auto e, parseEvent((*list)[i], where));
            events.push_back(std::move(e));
        } catch (const std::exception& e) {
            return makeError("{}: {}", where, e.what());
        }
    }
    return events;
}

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
