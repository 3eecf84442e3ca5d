#include "commands/CommandRegistry.h"

namespace tessera::baker {

CommandList registerAllCommands(CLI::App& root) {
    CommandList commands;
    commands.push_back(registerBakeCommand(root));
    commands.push_back(registerInfoCommand(root));
    commands.push_back(registerCaptureInfoCommand(root));
    return commands;
}

}  // namespace tessera::baker
