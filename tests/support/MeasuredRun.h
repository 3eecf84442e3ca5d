#pragma once
// Runs one of the build's programs as a child process and measures it: its exit status and
// its peak resident memory (the kernel's ru_maxrss of that child alone, from wait4), with its
// output kept in a log file. For the tests that guard how a program's memory grows.
//
// The kernel's peak of the child starts from what the forked copy of the caller holds (it
// is recorded at exec), so the measurement means something only from a small caller: a test
// executable of its own, or a test run alone. MeasuredRun::callerRssBytes says how small.

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tessera::test {

struct MeasuredRun {
    int exitCode = -1;  // -1: killed by a signal (or not started)
    uint64_t peakRssBytes = 0;
    uint64_t callerRssBytes = 0;  // the caller's resident memory when it forked the child
    std::string output;  // its stdout and stderr
};

// This process's resident memory now (VmRSS), 0 where /proc is not there.
inline uint64_t residentBytes() {
    std::ifstream status("/proc/self/status");
    std::string key;
    uint64_t kilobytes = 0;
    while (status >> key) {
        if (key == "VmRSS:") {
            status >> kilobytes;
            return kilobytes * 1024;
        }
        status.ignore(4096, '\n');
    }
    return 0;
}

inline MeasuredRun runMeasured(const std::vector<std::string>& argv, const std::filesystem::path& log) {
    MeasuredRun run;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    run.callerRssBytes = residentBytes();
    const pid_t pid = fork();
    if (pid < 0) return run;
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
        }
        execv(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.peakRssBytes = static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // Linux: kilobytes
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    run.output = text.str();
    return run;
}

}  // namespace tessera::test
