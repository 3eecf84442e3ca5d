// tessera-bake: turns a calibrated capture into a scene package, and the tools around it.
#include <CLI/CLI.hpp>

#include "commands/CommandRegistry.h"
#include "tessera/core/Log.h"
#include "tessera/core/MainGuard.h"
#include "tessera/core/Progress.h"

namespace {

int bakeMain(int argc, char** argv) {
    CLI::App root{"tessera-bake " TESSERA_VERSION
                  " — bakes photos and their calibration into a Tessera scene package"};
    root.require_subcommand(1);
    root.fallthrough();  // --quiet and --verbose also work after the subcommand
    bool quiet = false;
    bool verbose = false;
    root.add_flag("-q,--quiet", quiet, "Only print errors");
    root.add_flag("-v,--verbose", verbose, "Print more detail");
    root.set_version_flag("--version", "tessera-bake " TESSERA_VERSION);
    tessera::baker::CommandList commands = tessera::baker::registerAllCommands(root);

    CLI11_PARSE(root, argc, argv);
    if (quiet) {
        tessera::setLogLevel(tessera::LogLevel::Quiet);
        tessera::Progress::setQuiet(true);
    } else if (verbose) {
        tessera::setLogLevel(tessera::LogLevel::Verbose);
    }

    for (const auto& command : commands) {
        if (!command.app->parsed()) continue;
        tessera::Status status = command.run();
        if (!status) {
            tessera::logError("{}", status.error().message);
            return 1;
        }
        return 0;
    }
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    return tessera::runGuarded("tessera-bake", [&] { return bakeMain(argc, argv); });
}
