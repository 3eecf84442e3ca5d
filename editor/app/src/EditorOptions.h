#pragma once
// tessera-edit's command line, and the program's entry (parse, run, one error line).

#include <string>

#include "tessera/core/Result.h"
#include "tessera/shell/SharedFlags.h"

namespace tessera::edit {

struct EditorOptions {
    std::string package;     // may be empty: File > Open
    std::string screenshot;  // --screenshot FILE: render a few frames, save, exit
    int screenshotFrames = 5;
    std::string replay;      // --replay FILE: scripted input (Replay.h), then exit
    std::string dumpState;   // --dump-state FILE: the editor state as JSON at exit
    std::string size = "1280x800";
    float overlayOpacity = 0.6f;
    // --target-fps, --no-dynamic-resolution, --validation, --device. The novel view's dynamic
    // resolution is always off for --screenshot, --replay and --dump-state.
    shell::SharedFlags shared;
};

int runEditorMain(int argc, char** argv);
// The window's run (EditorWindow.cpp).
Status runEditorWindow(const EditorOptions& options);

}  // namespace tessera::edit
