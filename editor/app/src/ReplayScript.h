#pragma once
// The replay script of tessera-edit --replay FILE (played by ReplayPlayer, Replay.h): its
// events and their parser. No ImGui or window here, so the parser is tested and fuzzed on
// its own (tests/fuzz/ReplayFuzz.cpp). Safe for untrusted input: errors name the event.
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
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "tessera/core/Result.h"

namespace tessera::edit {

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
// The same on the file's contents; `where` names it in errors.
Result<std::vector<ReplayEvent>> parseReplay(std::string_view text, std::string_view where);

}  // namespace tessera::edit
