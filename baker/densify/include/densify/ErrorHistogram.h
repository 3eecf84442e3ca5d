#pragma once
// The median of many non-negative errors without keeping them: counts in bins of a fixed
// width up to a range (one more bin beyond it). A densify of thousands of views tallies
// hundreds of millions of pixel and reprojection errors; this keeps a fixed few hundred KB.

#include <cstdint>
#include <vector>

namespace tessera::densify {

class ErrorHistogram {
public:
    ErrorHistogram(double binWidth, double range);

    void add(double error);  // negative or NaN counts as 0
    uint64_t count() const { return m_count; }
    // The middle error (the upper one of an even count), as the centre of its bin (so within
    // half a bin width); 0 when empty, the range when it lies beyond it.
    double median() const;

private:
    double m_binWidth;
    std::vector<uint64_t> m_bins;  // the last: at or beyond the range
    uint64_t m_count = 0;
};

}  // namespace tessera::densify
