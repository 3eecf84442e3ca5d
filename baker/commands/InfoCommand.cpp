#include <memory>
#include <string>

#include "commands/CommandRegistry.h"
#include "tessera/core/Log.h"

namespace tessera::baker {

Command registerInfoCommand(CLI::App& root) {
    struct Options {
        std::string package;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* app = root.add_subcommand("info", "Print a scene package's header, views and "
                                                "the size of each chunk type");
    app->add_option("package", options->package, "Scene package (.tpk)")->required();
    app->add_flag("--json", options->json, "Machine-readable output");
    return Command{app, [options]() -> Status {
                       return makeError("{}: package reading is not built yet",
                                        options->package);
                   }};
}

}  // namespace tessera::baker
