#include "tessera/core/Log.h"

#include <atomic>

namespace tessera {
namespace {
std::atomic<LogLevel> g_level{LogLevel::Info};
}
LogLevel logLevel() { return g_level.load(std::memory_order_relaxed); }
void setLogLevel(LogLevel level) { g_level.store(level, std::memory_order_relaxed); }
}  // namespace tessera
