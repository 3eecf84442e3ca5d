#pragma once
// tessera-bake's subcommands. Each command file defines a register function that adds a
// CLI11 subcommand and returns what runs when it is chosen; main() only dispatches.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::baker {

struct Command {
    CLI::App* app;
    std::function<Status()> run;
};

using CommandList = std::vector<Command>;

// Every subcommand, in the order `--help` lists them.
CommandList registerAllCommands(CLI::App& root);

// "2G", "512M", "1.5GiB", "1000000": bytes (K, M, G, T are powers of 1024). Errors name
// the option.
Result<uint64_t> parseByteSize(const std::string& text, const std::string& option);

// Per-command registration (each in its own file).
Command registerInfoCommand(CLI::App& root);
Command registerBakeCommand(CLI::App& root);
Command registerMergeCommand(CLI::App& root);
Command registerCaptureInfoCommand(CLI::App& root);
Command registerSynthCommand(CLI::App& root);
Command registerExportGltfCommand(CLI::App& root);
Command registerExportWebCommand(CLI::App& root);
Command registerCaptureCommand(CLI::App& root);
Command registerDensifyCommand(CLI::App& root);

}  // namespace tessera::baker
