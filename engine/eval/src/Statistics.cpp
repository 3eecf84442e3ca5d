#include "tessera/eval/Statistics.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera::eval {
namespace {

double sortedPercentile(const std::vector<double>& s, double p) {
    if (s.empty()) return 0;
    const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(s.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(rank));
    const size_t hi = std::min(lo + 1, s.size() - 1);
    const double f = rank - static_cast<double>(lo);
    return s[lo] * (1 - f) + s[hi] * f;
}

}  // namespace

double percentile(std::span<const double> samples, double p) {
    std::vector<double> s(samples.begin(), samples.end());
    std::sort(s.begin(), s.end());
    return sortedPercentile(s, p);
}

double mean(std::span<const double> samples) {
    if (samples.empty()) return 0;
    double sum = 0;
    for (double v : samples) sum += v;
    return sum / static_cast<double>(samples.size());
}

BoxSummary boxSummary(std::span<const double> samples) {
    BoxSummary b;
    if (samples.empty()) return b;
    std::vector<double> s(samples.begin(), samples.end());
    std::sort(s.begin(), s.end());
    b.min = s.front();
    b.max = s.back();
    b.q1 = sortedPercentile(s, 25);
    b.median = sortedPercentile(s, 50);
    b.q3 = sortedPercentile(s, 75);
    const double iqr = b.q3 - b.q1;
    b.whiskerLow = b.q1;
    b.whiskerHigh = b.q3;
    for (double v : s)
        if (v >= b.q1 - 1.5 * iqr) {
            b.whiskerLow = std::min(v, b.q1);
            break;
        }
    for (auto it = s.rbegin(); it != s.rend(); ++it)
        if (*it <= b.q3 + 1.5 * iqr) {
            b.whiskerHigh = std::max(*it, b.q3);
            break;
        }
    return b;
}

}  // namespace tessera::eval
