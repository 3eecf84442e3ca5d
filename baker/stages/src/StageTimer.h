#pragma once
// Wall-clock timer for the per-stage timings the baker reports.

#include <chrono>

namespace tessera::baker {

class StageTimer {
public:
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }

private:
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

}  // namespace tessera::baker
