#pragma once
// Minimal logging to stderr. Tools print one "error: <file>: <what>" line on failure.

#include <fmt/format.h>

#include <cstdio>

namespace tessera {

enum class LogLevel { Quiet = 0, Info = 1, Verbose = 2 };
LogLevel logLevel();
void setLogLevel(LogLevel level);

template <class... Args>
void logInfo(fmt::format_string<Args...> format, Args&&... args) {
    if (logLevel() >= LogLevel::Info)
        fmt::print(stderr, "{}\n", fmt::format(format, std::forward<Args>(args)...));
}
template <class... Args>
void logVerbose(fmt::format_string<Args...> format, Args&&... args) {
    if (logLevel() >= LogLevel::Verbose)
        fmt::print(stderr, "{}\n", fmt::format(format, std::forward<Args>(args)...));
}
template <class... Args>
void logError(fmt::format_string<Args...> format, Args&&... args) {
    fmt::print(stderr, "error: {}\n", fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace tessera
