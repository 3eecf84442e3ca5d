#pragma once
// The last N frame times, for the FPS readout and the frame-time graph of the debug panel.

#include <cstddef>
#include <vector>

namespace tessera::ui {

class FrameTimeGraph {
public:
    explicit FrameTimeGraph(size_t capacity = 240);

    void add(double milliseconds);
    size_t size() const { return m_count; }
    // Oldest first.
    std::vector<float> samples() const;
    double meanMs() const;
    double maxMs() const;
    // Frames per second over the samples held (0 when empty).
    double fps() const;

    // An ImGui plot of the samples with the mean and maximum (inside an ImGui window).
    void draw(const char* label) const;

private:
    std::vector<double> m_ring;
    size_t m_next = 0, m_count = 0;
};

}  // namespace tessera::ui
