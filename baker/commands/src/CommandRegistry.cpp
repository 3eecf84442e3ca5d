#include "commands/CommandRegistry.h"

namespace tessera::baker {

CommandList registerAllCommands(CLI::App& root) {
    CommandList commands;
    // The order of `tessera-bake --help`: the pipeline first, then the inspectors.
    commands.push_back(registerCaptureCommand(root));
    commands.push_back(registerDensifyCommand(root));
    commands.push_back(registerSynthCommand(root));
    commands.push_back(registerBakeCommand(root));
    commands.push_back(registerMergeCommand(root));
    commands.push_back(registerCaptureInfoCommand(root));
    commands.push_back(registerInfoCommand(root));
    commands.push_back(registerExportGltfCommand(root));
    commands.push_back(registerExportWebCommand(root));
    return commands;
}

}  // namespace tessera::baker
