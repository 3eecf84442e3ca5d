#pragma once
// The CPU time the calling thread has used, in milliseconds. For host costs measured per
// frame: unlike a wall clock, it does not count time spent blocked (fences, vsync) nor the
// work of other threads on the same cores -- such as lavapipe's rasteriser threads, which
// would otherwise make a CPU-rendered frame's host cost look like its GPU cost.

#include <time.h>

namespace tessera {

inline double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

}  // namespace tessera
