#pragma once
// tessera-edit --replay FILE: a script of user input played into the real GUI, frame by
// frame. Before each frame's ImGui::NewFrame the player writes the mouse position, the
// buttons and the keys into ImGuiIO (and typed characters into its queue), so every panel
// sees exactly what a user's input would give it; nothing in the editor takes a shortcut.
// The script's format and its parser are in ReplayScript.h.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "GpuImages.h"
#include "ReplayScript.h"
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
