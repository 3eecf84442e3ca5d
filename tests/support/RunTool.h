#pragma once
// Runs one of the build's programs as a user would, through the shell: its exit status and
// its stdout and stderr together. For the tests that drive the real binaries (tessera-bake's
// commands and refusals, sharded bakes and merge).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace tessera::test {

struct ToolRun {
    int exitCode = -1;  // -1: killed by a signal (or not started)
    std::string output;  // stdout and stderr, interleaved as written
};

// `command` is a shell command line; its stderr is joined to its stdout.
inline ToolRun runTool(const std::string& command) {
    ToolRun run;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    EXPECT_NE(pipe, nullptr) << command;
    if (!pipe) return run;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
    const int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

// build/bin/tessera-bake with `arguments` (a shell-quoted string).
inline ToolRun runBake(const std::string& arguments) {
    return runTool(std::string(TESSERA_BIN_DIR "/tessera-bake ") + arguments);
}

}  // namespace tessera::test
