#include "EditorOptions.h"

#include <CLI/CLI.hpp>

#include <algorithm>

#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/core/MainGuard.h"

namespace tessera::edit {

namespace {

// The files the editor writes on its own (the save dialog checks its path when it saves).
Status checkEditorOutputs(const EditorOptions& o) {
    if (!o.screenshot.empty()) TESSERA_CHECK(checkOutputFile(o.screenshot, "--screenshot"));
    if (!o.dumpState.empty()) TESSERA_CHECK(checkOutputFile(o.dumpState, "--dump-state"));
    return {};
}

}  // namespace

int runEditorMain(int argc, char** argv) {
    CLI::App app{"tessera-edit " TESSERA_VERSION
                 " — inspects and corrects the per-superpixel labels of a Tessera scene package\n"
                 "Input view: hover a superpixel to see it, click to pin it, 1 / 2 / 3 set its label to "
                 "FPLAN / PLAN / SWARP, B toggles the brush (1 / 2 / 3 then choose its label). "
                 "Novel view: WASD move, Q/E down/up, right mouse button looks, wheel sets the "
                 "speed, left click picks the superpixel under the cursor. Ctrl+Z / Ctrl+Y undo / redo."};
    EditorOptions o;
    app.add_option("package", o.package, "Scene package (.tpk) to open");
    app.add_option("--screenshot", o.screenshot,
                   "Open the editor with the overlay on the first view and the novel view, render a "
                   "few frames (with --replay: at the end of the script), save the window as a PNG and exit (tests)");
    app.add_option("--replay", o.replay,
                   "Play a JSON script of mouse and key events into the GUI, frame by frame, then exit "
                   "(events aim at named widgets or at image pixels of the input and novel views; "
                   "it can take screenshots and dump the state on the way; see editor/app/src/Replay.h)")
        ->check(CLI::ExistingFile);
    app.add_option("--dump-state", o.dumpState,
                   "At exit, write the editor state as JSON: hovered and pinned superpixels, edited labels, "
                   "undo depth, keyframes, status and error lines, the last novel-view pick");
    app.add_option("--frames", o.screenshotFrames, "Frames rendered before --screenshot saves")->check(CLI::Range(1, 1000));
    app.add_option("--size", o.size, "Window size WxH")->capture_default_str();
    app.add_option("--overlay-opacity", o.overlayOpacity, "Label tint opacity 0..1 at start")
        ->check(CLI::Range(0.0f, 1.0f))->capture_default_str();
    shell::addSharedFlags(app, o.shared);
    app.set_version_flag("--version", "tessera-edit " TESSERA_VERSION);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    return runGuarded("tessera-edit", [&] {
        Status status = checkEditorOutputs(o);
        if (status) status = runEditorWindow(o);
        if (!status) {
            std::string message = status.error().message;
            std::replace(message.begin(), message.end(), '\n', ' ');
            logError("{}", message);
            return 1;
        }
        return 0;
    });
}

}  // namespace tessera::edit
