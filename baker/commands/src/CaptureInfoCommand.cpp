#include <fmt/format.h>

#include <memory>
#include <string>

#include "colmap/CaptureInfo.h"
#include "commands/CommandRegistry.h"

namespace tessera::baker {

Command registerCaptureInfoCommand(CLI::App& root) {
    struct Options {
        std::string capture;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand(
        "capture-info", "Print what a capture folder (images/, sparse/, optional gt/) holds");
    app->add_option("capture", options->capture, "Capture folder")->required();
    app->add_flag("--json", options->json, "Machine-readable output");
    return Command{app, [options]() -> Status {
                       TESSERA_TRY(colmap::CaptureInfo info,
                                   colmap::inspectCapture(options->capture));
                       if (options->json)
                           fmt::print("{}\n", colmap::captureInfoJson(info).dump(2));
                       else
                           fmt::print("{}", colmap::captureInfoText(info));
                       return {};
                   }};
}

}  // namespace tessera::baker
