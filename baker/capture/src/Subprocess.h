#pragma once
// Runs a program as a child process (no shell), hands each line it prints (stdout and stderr
// merged) to a callback and appends it to a log file, and returns its exit status.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::capture {

struct ProcessResult {
    int exitCode = 0;   // the program's exit status; 128 + signal when it was killed
    std::string tail;   // its last lines, for error messages
};

// argv[0] is looked up in PATH. `env` entries ("NAME=value") are added to the environment.
// An error only when the program cannot be started or the log cannot be written.
Result<ProcessResult> runProcess(const std::vector<std::string>& argv,
                                 const std::vector<std::string>& env,
                                 const std::filesystem::path& logFile,
                                 const std::function<void(const std::string&)>& onLine);

// The full path of a program found in PATH, or empty.
std::filesystem::path findProgram(const std::string& name);

}  // namespace tessera::capture
