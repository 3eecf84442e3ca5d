#include "tessera/core/Progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace tessera {
namespace {
std::atomic<bool> g_quiet{false};

std::string formatSeconds(double s) {
    if (s < 60) return fmt::format("{:.1f}s", s);
    int total = static_cast<int>(s + 0.5);
    return fmt::format("{}m{:02d}s", total / 60, total % 60);
}
}  // namespace

void Progress::setQuiet(bool quiet) { g_quiet = quiet; }

Progress::Progress(std::string label, uint64_t total, std::string unit)
    : m_label(std::move(label)), m_unit(std::move(unit)), m_total(total),
      m_start(std::chrono::steady_clock::now()), m_lastDraw(m_start),
      m_terminal(::isatty(STDERR_FILENO) != 0) {
    if (!g_quiet && m_terminal) draw(0, false);
}

Progress::~Progress() { finish(); }

void Progress::advance(uint64_t steps) {
    uint64_t done = m_done.fetch_add(steps) + steps;
    if (g_quiet) return;
    std::lock_guard lock(m_mutex);
    if (m_finished) return;
    auto now = std::chrono::steady_clock::now();
    if (m_terminal) {
        if (now - m_lastDraw < std::chrono::milliseconds(100) && done < m_total) return;
        m_lastDraw = now;
        draw(done, false);
    } else {
        // Plain lines every 25 %: readable in a CI log.
        int percent = m_total ? static_cast<int>(100 * done / m_total) : 100;
        if (percent / 25 > m_lastPercentLogged / 25 && percent < 100) {
            m_lastPercentLogged = percent;
            draw(done, false);
        }
    }
}

double Progress::finish() {
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    std::lock_guard lock(m_mutex);
    if (m_finished) return elapsed;
    m_finished = true;
    if (!g_quiet) draw(m_done.load(), true);
    return elapsed;
}

void Progress::draw(uint64_t done, bool final) {
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    double fraction = m_total ? static_cast<double>(done) / static_cast<double>(m_total) : 1.0;
    if (fraction > 1.0) fraction = 1.0;
    std::string tail;
    if (final)
        tail = fmt::format("done in {}", formatSeconds(elapsed));
    else if (done > 0)
        tail = fmt::format("ETA {}", formatSeconds(elapsed / fraction - elapsed));
    std::string counts = fmt::format("{}/{}{}{}", done, m_total, m_unit.empty() ? "" : " ",
                                     m_unit);
    if (m_terminal) {
        constexpr int kWidth = 30;
        int filled = static_cast<int>(fraction * kWidth);
        std::string bar(static_cast<size_t>(filled), '#');
        bar.append(static_cast<size_t>(kWidth - filled), '.');
        fmt::print(stderr, "\r\033[K{:<14} [{}] {:3.0f}% {} {}{}", m_label, bar,
                   100 * fraction, counts, tail, final ? "\n" : "");
    } else {
        fmt::print(stderr, "{}: {:.0f}% {} {}\n", m_label, 100 * fraction, counts, tail);
    }
    std::fflush(stderr);
}

}  // namespace tessera
