#include "commands/CommandRegistry.h"

namespace tessera::baker {

CommandList registerAllCommands(CLI::App& root) {
    CommandList commands;
    commands.push_back(registerInfoCommand(root));
    commands.push_back(registerSynthCommand(root));
    return commands;
}

}  // namespace tessera::baker
