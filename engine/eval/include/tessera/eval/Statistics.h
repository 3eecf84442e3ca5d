#pragma once
// Order statistics of timing samples (frame times): medians and percentiles, with linear
// interpolation between order statistics (numpy's default), and the five numbers of a box plot.

#include <span>

namespace tessera::eval {

// p in [0, 100]; 0 for no samples.
double percentile(std::span<const double> samples, double p);
inline double median(std::span<const double> samples) {
    return percentile(samples, 50);
}
double mean(std::span<const double> samples);

// Tukey's box plot: quartiles, and whiskers at the furthest samples within 1.5 IQR.
struct BoxSummary {
    double min = 0, whiskerLow = 0, q1 = 0, median = 0, q3 = 0, whiskerHigh = 0, max = 0;
};
BoxSummary boxSummary(std::span<const double> samples);

}  // namespace tessera::eval
