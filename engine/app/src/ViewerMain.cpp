#include "tessera/app/ViewerMain.h"

#include <algorithm>
#include <filesystem>

#include "Bench.h"
#include "Eval.h"
#include "Headless.h"
#include "SceneCameras.h"
#include "ViewerOptions.h"
#include "WindowedViewer.h"
#include "tessera/core/Log.h"
#include "tessera/core/MainGuard.h"
#include "tessera/core/Progress.h"
#include "tessera/format/PackageReader.h"

namespace tessera::app {
namespace {

// Bad input is reported before any Vulkan work: a missing, corrupt or unknown-version
// package (the reader validates the header and table of contents without decoding).
Status checkPackage(const std::string& package) {
    if (!std::filesystem::exists(package)) return makeError("{}: no such file", package);
    TESSERA_CHECK(format::PackageReader::open(package));
    return {};
}

Status run(const ViewerOptions& o, const RendererFactory& factory) {
    TESSERA_CHECK(validateOptions(o));
    TESSERA_CHECK(checkOutputs(o));
    TESSERA_CHECK(checkPackage(o.package));
    std::optional<ibr::CameraPath> path;
    if (!isBuiltinPath(o.path)) {
        TESSERA_TRY(path, ibr::CameraPath::load(o.path));
    }
    if (o.bench) return runBench(o, factory);
    if (o.eval) return runEval(o, factory);
    return o.headless ? runHeadless(o, factory, path) : runWindowed(o, factory);
}

// Errors are one line: multi-line details (e.g. a device list) are joined.
std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

}  // namespace

int runViewer(int argc, const char* const* argv, const RendererFactory& factory) {
    CLI::App app{"tessera-view " TESSERA_VERSION
                 " — walks through a Tessera scene package (selective image-based rendering)\n"
                 "Window: WASD move, Q/E down/up, right mouse button looks, wheel sets the speed, "
                 "shift runs, N jumps to the nearest input view, R resets, K adds a path keyframe, "
                 "F1 hides the panel, Esc quits."};
    ViewerOptions options;
    addViewerOptions(app, options);
    app.set_version_flag("--version", "tessera-view " TESSERA_VERSION);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    if (options.quiet) {
        setLogLevel(LogLevel::Quiet);
        Progress::setQuiet(true);
    }
    return runGuarded("tessera-view", [&] {
        const Status status = run(options, factory);
        if (!status) {
            logError("{}", oneLine(status.error().message));
            return 1;
        }
        return 0;
    });
}

}  // namespace tessera::app
