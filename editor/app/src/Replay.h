#pragma once
// tessera-edit --replay FILE: a script of user input played into the real GUI, frame by
// frame. Before each frame's ImGui::NewFrame the player writes the mouse position, the
// buttons and the keys into ImGuiIO (and typed characters into its queue), so every panel
// sees exactly what a user's input would give it; nothing in the editor takes a shortcut.
//
// The file is JSON: {"events": [ ... ]}, played in order, one step per frame; an event may
// name the earliest "frame" it starts at. Events (targets below):
//   {"move": T}                          the mouse goes to T
//   {"click": T, "button": "left"}       move and press, then release (two frames)
//   {"drag": {"from": T, "to": T, "steps": 8}}  press at from, move in steps, release at to
//   {"down": "left"} / {"up": "left"}    a button alone ("left", "right")
//   {"key": "ctrl+z", "hold": 1}         a key (with ctrl/shift/alt) held for some frames
//   {"text": "abc"}                      typed characters
//   {"wait": 5}                          frames with nothing new
//   {"screenshot": "FILE.png"}           the window after one more frame, as a PNG
//   {"dump": "FILE.json"}                the state as JSON (as --dump-state) after the event
//                                        before, in its last frame
// Targets: {"panel": "overlay" | "novel", "image_px": [x, y]} — a pixel of the input view's
// image or of the novel view's frame; {"widget": NAME} — the centre of a named widget (the
// panels name theirs: "package.save-as", "path.add", "inspector.PLAN", ...); {"screen": [x, y]}.
// A widget is aimed at once it has been in the same place for two frames (a popup's button
// is placed in its window's second frame); a target not on screen yet is waited for, up to
// 60 frames.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "GpuImages.h"
#include "tessera/core/Result.h"

namespace tessera::edit {

// Where things are on screen, as the panels drew them in the last frame.
struct ScreenTargets {
    struct Image {
        ScreenRect rect;
        int width = 0, height = 0;  // the image's pixels shown in rect
    };
    std::map<std::string, ScreenRect> widgets;
    std::map<std::string, Image> images;  // "overlay", "novel"
};

struct ReplayTarget {
    enum class Kind { Screen, Widget, Image } kind = Kind::Screen;
    std::string name;
    Eigen::Vector2d point{0, 0};  // screen pixels (Screen) or image pixels (Image)
};

struct ReplayEvent {
    enum class Kind { Move, Click, Drag, Down, Up, Key, Text, Wait, Screenshot, Dump } kind = Kind::Wait;
    int frame = -1;  // earliest frame; -1: right after the previous event
    ReplayTarget target, to;
    int button = 0;
    int steps = 8;   // drag
    int frames = 1;  // wait, key hold
    int key = -1;    // GLFW key code
    bool ctrl = false, shift = false, alt = false;
    std::string text;  // typed text, or the screenshot / dump file
};

// Errors name the file and the event.
Result<std::vector<ReplayEvent>> loadReplay(const std::filesystem::path& file);

// What a frame asks of the window besides input.
struct ReplayRequests {
    std::string screenshot, dump;
};

class ReplayPlayer {
public:
    explicit ReplayPlayer(std::vector<ReplayEvent> events) : m_events(std::move(events)) {}
    // Advances the script by one frame and writes the input into ImGuiIO (call it between
    // the backend's frame start and ImGui::NewFrame). Errors: a target that never appeared.
    Result<ReplayRequests> step(int frame, const ScreenTargets& targets);
    bool finished() const { return m_next >= m_events.size(); }

private:
    Result<ReplayRequests> play(int frame, const ScreenTargets& targets);
    std::optional<Eigen::Vector2d> resolve(const ReplayTarget& target, const ScreenTargets& targets) const;
    void apply();

    std::vector<ReplayEvent> m_events;
    ScreenTargets m_previous;  // the frame before's, to see that a widget stays put
    size_t m_next = 0;
    int m_substep = 0;   // frames spent on the current event
    int m_waited = 0;    // frames its target has been missing
    Eigen::Vector2d m_mouse{-1, -1};
    bool m_buttons[2] = {false, false};
    std::vector<int> m_keysDown;
    int m_keyFramesLeft = 0;
    bool m_ctrl = false, m_shift = false, m_alt = false;
};

}  // namespace tessera::edit
