#include "densify/ErrorHistogram.h"

#include <algorithm>
#include <cmath>

namespace tessera::densify {

ErrorHistogram::ErrorHistogram(double binWidth, double range)
    : m_binWidth(binWidth), m_bins(static_cast<size_t>(std::ceil(range / binWidth)) + 1, 0) {}

void ErrorHistogram::add(double error) {
    const double bin = error > 0 ? error / m_binWidth : 0.0;  // NaN: 0
    const size_t last = m_bins.size() - 1;
    ++m_bins[bin >= static_cast<double>(last) ? last : static_cast<size_t>(bin)];
    ++m_count;
}

double ErrorHistogram::median() const {
    if (m_count == 0) return 0;
    uint64_t seen = 0;
    for (size_t b = 0; b + 1 < m_bins.size(); ++b) {
        seen += m_bins[b];
        if (seen > m_count / 2) return (static_cast<double>(b) + 0.5) * m_binWidth;
    }
    return static_cast<double>(m_bins.size() - 1) * m_binWidth;
}

}  // namespace tessera::densify
