#include "bake/SuperpixelScale.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tessera::baker {

SuperpixelScaleSurvey::SuperpixelScaleSurvey(SuperpixelScaleOptions options) : m_options(options) {}

void SuperpixelScaleSurvey::addView(int width, int height, uint64_t observations) {
    if (width <= 0 || height <= 0) return;
    ++m_views;
    m_pixels += static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
    m_observations += observations;
}

double SuperpixelScaleSurvey::samplesPerPixel() const {
    return m_pixels ? static_cast<double>(m_observations) / static_cast<double>(m_pixels) : 0.0;
}

double SuperpixelScaleSurvey::meanViewPixels() const {
    return m_views ? static_cast<double>(m_pixels) / static_cast<double>(m_views) : 0.0;
}

namespace {

double clampSize(double size, const SuperpixelScaleOptions& o) {
    return std::clamp(size, static_cast<double>(std::min(o.minSize, o.referenceSize)),
                      static_cast<double>(o.referenceSize));
}

}  // namespace

double SuperpixelScaleSurvey::resolutionSize() const {
    // Edge length in proportion to the view's: the same share of the view per superpixel.
    return clampSize(m_options.referenceSize * std::sqrt(meanViewPixels() / m_options.referencePixels), m_options);
}

double SuperpixelScaleSurvey::sampleSize() const {
    const double density = samplesPerPixel();
    return density > 0 ? clampSize(std::sqrt(m_options.minSamples / density), m_options)
                       : static_cast<double>(m_options.referenceSize);
}

int SuperpixelScaleSurvey::chosenSize() const {
    if (!m_views) return m_options.referenceSize;
    return static_cast<int>(std::lround(std::max(resolutionSize(), sampleSize())));
}

std::string SuperpixelScaleSurvey::describe() const {
    return fmt::format("{} px ({:.2f} MP views: {:.1f} px; {:.3f} well-seen dense samples a pixel: {:.1f} px hold {:g})",
                       chosenSize(), meanViewPixels() / 1e6, resolutionSize(), samplesPerPixel(), sampleSize(),
                       m_options.minSamples);
}

}  // namespace tessera::baker
