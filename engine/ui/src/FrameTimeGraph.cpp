#include "tessera/ui/FrameTimeGraph.h"

#include <imgui.h>

#include <algorithm>
#include <cassert>
#include <fmt/format.h>

namespace tessera::ui {

FrameTimeGraph::FrameTimeGraph(size_t capacity) : m_ring(capacity, 0.0) { assert(capacity > 0); }

void FrameTimeGraph::add(double milliseconds) {
    m_ring[m_next] = milliseconds;
    m_next = (m_next + 1) % m_ring.size();
    m_count = std::min(m_count + 1, m_ring.size());
}

std::vector<float> FrameTimeGraph::samples() const {
    std::vector<float> out;
    out.reserve(m_count);
    const size_t first = (m_next + m_ring.size() - m_count) % m_ring.size();
    for (size_t i = 0; i < m_count; ++i)
        out.push_back(static_cast<float>(m_ring[(first + i) % m_ring.size()]));
    return out;
}

double FrameTimeGraph::meanMs() const {
    if (m_count == 0) return 0;
    double sum = 0;
    for (float s : samples()) sum += s;
    return sum / static_cast<double>(m_count);
}

double FrameTimeGraph::maxMs() const {
    double best = 0;
    for (float s : samples()) best = std::max(best, static_cast<double>(s));
    return best;
}

double FrameTimeGraph::fps() const {
    const double mean = meanMs();
    return mean > 0 ? 1000.0 / mean : 0;
}

void FrameTimeGraph::draw(const char* label) const {
    const std::vector<float> values = samples();
    const std::string overlay = fmt::format("mean {:.2f} ms  max {:.2f} ms", meanMs(), maxMs());
    // Scale to twice the mean so spikes stand out without one spike flattening the rest.
    const float top = static_cast<float>(std::max(maxMs(), 2.0 * meanMs()));
    ImGui::PlotLines(label, values.data(), static_cast<int>(values.size()), 0, overlay.c_str(),
                     0.0f, std::max(top, 1.0f), ImVec2(0, 60));
}

}  // namespace tessera::ui
