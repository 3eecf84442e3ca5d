#pragma once
// What a headless walk tells about streaming: the distribution of the frames' render times
// (the renderer's own work and its waits for views, not the PNG writing) and how views came
// and went: decodes per second of walking, the most views held decoded and resident at once.
// Printed at the end of `tessera-view --headless`, so that a walk through a long capture
// shows whether it stalls.

#include <cstdint>
#include <string>
#include <vector>

#include "tessera/renderer/Renderer.h"

namespace tessera::app {

class StreamingStats {
public:
    // One frame: its render time and the renderer's stats after it.
    void add(double renderMs, const renderer::FrameStats& stats);

    size_t frames() const { return m_ms.size(); }
    // The q-quantile (0..1) of the render times, nearest rank; 0 without frames.
    double quantileMs(double q) const;
    double maxMs() const;
    uint64_t decodes() const { return m_decodes; }  // views decoded during the walk
    int mostDecodesInAFrame() const { return m_mostDecodesInAFrame; }
    int mostDecoded() const { return m_mostDecoded; }
    int mostResident() const { return m_mostResident; }
    uint64_t mostHostBytes() const { return m_mostHostBytes; }
    uint64_t mostGpuBytes() const { return m_mostGpuBytes; }

    // One line: "frame time median .. p90 .. p99 .. max ..; N views decoded (R per second at
    // FPS frames per second of path), ...".
    std::string summary(double fps) const;

private:
    std::vector<double> m_ms;
    uint64_t m_lastDecoded = 0, m_decodes = 0;
    int m_mostDecodesInAFrame = 0, m_mostDecoded = 0, m_mostResident = 0;
    uint64_t m_mostHostBytes = 0, m_mostGpuBytes = 0;
};

}  // namespace tessera::app
