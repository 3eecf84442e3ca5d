#pragma once
// Dynamic resolution for interactive viewing: the scale (0..1 of the window's size) at which
// to render so that frames take about the target time, from the measured frame times. As in
// game engines: while the camera moves the scale follows the frame time; once the camera
// stops it refines to full resolution over the next frames, since a still picture may take
// longer.
//
// Steady, not oscillating: frame times are smoothed (exponential mean), the scale moves in
// fixed steps (each a new render-target size, so few distinct sizes ever exist), at most one
// step per `settleFrames` frames, down only when the smoothed time is above the target by
// more than `tolerance`, and up only when the larger scale is predicted to fit (time
// assumed proportional to pixels) with the same margin.

namespace tessera::ui {

struct DynamicResolutionOptions {
    double targetMs = 1000.0 / 30;  // --target-fps 30
    double minScale = 0.25;
    double step = 0.125;            // scales are minScale + k * step, up to 1
    double tolerance = 0.1;         // relative dead band around the target
    int settleFrames = 6;           // frames between steps: the new size's times come in first
    int stillFrames = 10;           // frames without camera motion before refining
    double smoothing = 0.3;         // weight of the newest frame in the mean
};

class DynamicResolution {
public:
    explicit DynamicResolution(DynamicResolutionOptions options = {}, bool enabled = true);

    // The scale to render the next frame at.
    double scale() const { return m_enabled ? m_scale : 1.0; }
    bool enabled() const { return m_enabled; }
    void setEnabled(bool enabled) { m_enabled = enabled; }
    // The smoothed frame time the controller acts on (ms), 0 before the first frame.
    double smoothedMs() const { return m_meanMs; }
    bool refining() const { return m_still >= m_options.stillFrames; }

    // After each frame: how long it took (ms, at the scale it was rendered at) and whether
    // the camera moved since the frame before.
    void update(double frameMs, bool cameraMoved);

    // A pixel size at `scale` of `full` (at least 1).
    static int scaled(int full, double scale);

private:
    DynamicResolutionOptions m_options;
    bool m_enabled = true;
    double m_scale = 1.0;
    double m_meanMs = 0;
    int m_sinceStep = 0;
    int m_still = 0;
};

}  // namespace tessera::ui
