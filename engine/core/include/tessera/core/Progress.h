#pragma once
// Progress: a progress bar with count and ETA on a terminal, plain periodic lines otherwise
// (logs, CI). Thread-safe: workers call advance() concurrently.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace tessera {

class Progress {
public:
    // label: what is being done ("superpixels"); total: number of steps; unit: "views".
    Progress(std::string label, uint64_t total, std::string unit = "");
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(uint64_t steps = 1);
    // Prints the final line (idempotent); returns elapsed seconds.
    double finish();

    // Silences every Progress in the process (e.g. --quiet, tests).
    static void setQuiet(bool quiet);

private:
    void draw(uint64_t done, bool final);

    std::string m_label;
    std::string m_unit;
    uint64_t m_total;
    std::atomic<uint64_t> m_done{0};
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_lastDraw;
    std::mutex m_mutex;
    bool m_finished = false;
    bool m_terminal;
    int m_lastPercentLogged = -1;
};

}  // namespace tessera
