#pragma once
// tessera-edit's command line, and the program's entry (parse, run, one error line).

#include <optional>
#include <string>

#include "tessera/core/Result.h"

namespace tessera::edit {

struct EditorOptions {
    std::string package;     // may be empty: File > Open
    std::string screenshot;  // --screenshot FILE: render a few frames, save, exit
    int screenshotFrames = 5;
    std::string replay;      // --replay FILE: scripted input (Replay.h), then exit
    std::string dumpState;   // --dump-state FILE: the editor state as JSON at exit
    std::string size = "1280x800";
    float overlayOpacity = 0.6f;
    // The novel view holds this frame rate by dynamic resolution (--target-fps; off with
    // --no-dynamic-resolution, and always off for --screenshot, --replay and --dump-state).
    double targetFps = 30;
    bool dynamicResolution = true;
    bool validation = false;
    std::optional<uint32_t> device;
};

int runEditorMain(int argc, char** argv);
// The window's run (EditorWindow.cpp).
Status runEditorWindow(const EditorOptions& options);

}  // namespace tessera::edit
