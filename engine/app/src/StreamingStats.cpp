#include "tessera/app/StreamingStats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tessera::app {

void StreamingStats::add(double renderMs, const renderer::FrameStats& stats) {
    m_ms.push_back(renderMs);
    // The views the first frame waited for count as its decodes.
    const uint64_t before = m_lastDecoded;
    const uint64_t now = std::max(stats.viewsDecoded, before);
    m_mostDecodesInAFrame = std::max(m_mostDecodesInAFrame, int(now - before));
    m_decodes += now - before;
    m_lastDecoded = now;
    m_mostDecoded = std::max(m_mostDecoded, stats.decodedViews);
    m_mostResident = std::max(m_mostResident, stats.residentViews);
    m_mostHostBytes = std::max(m_mostHostBytes, stats.hostBytesResident);
    m_mostGpuBytes = std::max(m_mostGpuBytes, stats.gpuBytesResident);
}

double StreamingStats::quantileMs(double q) const {
    if (m_ms.empty()) return 0;
    std::vector<double> sorted = m_ms;
    std::sort(sorted.begin(), sorted.end());
    const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * double(sorted.size()));
    return sorted[size_t(std::clamp(rank, 1.0, double(sorted.size()))) - 1];
}

double StreamingStats::maxMs() const {
    return m_ms.empty() ? 0 : *std::max_element(m_ms.begin(), m_ms.end());
}

std::string StreamingStats::summary(double fps) const {
    const double walkSeconds = fps > 0 ? double(m_ms.size()) / fps : 0;
    return fmt::format(
        "streaming: {} frames, render time median {:.1f} ms, p90 {:.1f}, p99 {:.1f}, max {:.1f}; "
        "{} views decoded ({:.1f} per second of the path at {:g} fps, at most {} in one frame); "
        "at most {} views decoded ({:.0f} MB host) and {} resident ({:.0f} MB GPU) at once",
        m_ms.size(), quantileMs(0.5), quantileMs(0.9), quantileMs(0.99), maxMs(), m_decodes,
        walkSeconds > 0 ? double(m_decodes) / walkSeconds : 0.0, fps, m_mostDecodesInAFrame, m_mostDecoded,
        double(m_mostHostBytes) / 1e6, m_mostResident, double(m_mostGpuBytes) / 1e6);
}

}  // namespace tessera::app
