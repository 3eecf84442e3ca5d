#include "Subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

extern char** environ;

namespace tessera::capture {

namespace fs = std::filesystem;

fs::path findProgram(const std::string& name) {
    if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? fs::path(name) : fs::path();
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
        if (access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

Result<ProcessResult> runProcess(const std::vector<std::string>& argv,
                                 const std::vector<std::string>& env, const fs::path& logFile,
                                 const std::function<void(const std::string&)>& onLine) {
    const fs::path program = findProgram(argv.at(0));
    if (program.empty()) return makeError("{}: program not found in PATH", argv[0]);
    std::ofstream log(logFile, std::ios::app);
    if (!log) return makeError("{}: cannot open the log for writing", logFile.string());
    log << "$";
    for (const auto& a : argv) log << ' ' << a;
    log << '\n';

    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        return makeError("{}: cannot create a pipe: {}", argv[0], std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);

    std::vector<std::string> envStrings;
    for (char** e = environ; *e; ++e) envStrings.emplace_back(*e);
    envStrings.insert(envStrings.end(), env.begin(), env.end());
    std::vector<char*> envp, args;
    for (auto& s : envStrings) envp.push_back(s.data());
    envp.push_back(nullptr);
    std::vector<std::string> argvCopy = argv;
    for (auto& s : argvCopy) args.push_back(s.data());
    args.push_back(nullptr);

    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, args.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (spawned != 0) {
        close(fds[0]);
        return makeError("{}: cannot start: {}", program.string(), std::strerror(spawned));
    }

    // Lines end at '\n' or '\r' (COLMAP redraws some lines in place).
    std::deque<std::string> tail;
    std::string line;
    char buffer[4096];
    auto emit = [&]() {
        if (line.empty()) return;
        log << line << '\n';
        onLine(line);
        tail.push_back(line);
        if (tail.size() > 12) tail.pop_front();
        line.clear();
    };
    for (;;) {
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        for (ssize_t i = 0; i < n; ++i) {
            if (buffer[i] == '\n' || buffer[i] == '\r') emit();
            else line.push_back(buffer[i]);
        }
    }
    emit();
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    ProcessResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    for (const auto& l : tail) result.tail += l + "\n";
    log.flush();
    if (!log) return makeError("{}: writing the log failed", logFile.string());
    return result;
}

}  // namespace tessera::capture
