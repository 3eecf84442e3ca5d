#include "tessera/ui/DynamicResolution.h"

#include <algorithm>
#include <cmath>

namespace tessera::ui {

DynamicResolution::DynamicResolution(DynamicResolutionOptions options, bool enabled)
    : m_options(options), m_enabled(enabled) {
    m_options.minScale = std::clamp(m_options.minScale, 0.05, 1.0);
    m_options.step = std::clamp(m_options.step, 0.01, 1.0);
    m_options.settleFrames = std::max(1, m_options.settleFrames);
    m_options.smoothing = std::clamp(m_options.smoothing, 0.01, 1.0);
}

int DynamicResolution::scaled(int full, double scale) {
    return std::max(1, int(std::lround(full * std::clamp(scale, 0.0, 1.0))));
}

void DynamicResolution::update(double frameMs, bool cameraMoved) {
    if (!std::isfinite(frameMs) || frameMs < 0) return;
    m_still = cameraMoved ? 0 : m_still + 1;
    m_meanMs = m_meanMs > 0 ? m_meanMs + m_options.smoothing * (frameMs - m_meanMs) : frameMs;
    ++m_sinceStep;
    if (!m_enabled || m_sinceStep < m_options.settleFrames) return;

    const double up = std::min(1.0, m_scale + m_options.step);
    const double down = std::max(m_options.minScale, m_scale - m_options.step);
    double next = m_scale;
    if (refining()) {
        next = up;  // a still camera: full resolution, whatever it costs
    } else if (m_meanMs > m_options.targetMs * (1 + m_options.tolerance)) {
        next = down;
    } else {
        // Time grows with the pixels: the next scale up must fit with the same margin.
        const double predicted = m_meanMs * (up * up) / (m_scale * m_scale);
        if (predicted < m_options.targetMs * (1 - m_options.tolerance)) next = up;
    }
    if (next != m_scale) {
        // The mean was measured at the old size: the new size starts from its prediction.
        m_meanMs *= (next * next) / (m_scale * m_scale);
        m_scale = next;
        m_sinceStep = 0;
    }
}

}  // namespace tessera::ui
