// Medians, percentiles (linear interpolation, numpy's default) and the box plot's numbers.
#include <gtest/gtest.h>

#include <vector>

#include "tessera/eval/Statistics.h"

namespace tessera::eval {
namespace {

TEST(Statistics, MedianAndPercentiles) {
    const std::vector<double> odd{5, 1, 3};
    EXPECT_DOUBLE_EQ(median(odd), 3);
    const std::vector<double> even{4, 1, 3, 2};
    EXPECT_DOUBLE_EQ(median(even), 2.5);
    std::vector<double> ten;
    for (int i = 1; i <= 10; ++i) ten.push_back(i);
    EXPECT_DOUBLE_EQ(percentile(ten, 90), 9.1);  // numpy.percentile(range(1, 11), 90)
    EXPECT_DOUBLE_EQ(percentile(ten, 0), 1);
    EXPECT_DOUBLE_EQ(percentile(ten, 100), 10);
    EXPECT_DOUBLE_EQ(mean(ten), 5.5);
    EXPECT_DOUBLE_EQ(median(std::vector<double>{}), 0);
    EXPECT_DOUBLE_EQ(median(std::vector<double>{7}), 7);
}

TEST(Statistics, BoxSummaryPutsOutliersBeyondTheWhiskers) {
    std::vector<double> s{10, 11, 12, 13, 14, 15, 16, 17, 18, 100};
    const BoxSummary b = boxSummary(s);
    EXPECT_DOUBLE_EQ(b.min, 10);
    EXPECT_DOUBLE_EQ(b.max, 100);
    EXPECT_DOUBLE_EQ(b.median, 14.5);
    EXPECT_DOUBLE_EQ(b.q1, 12.25);
    EXPECT_DOUBLE_EQ(b.q3, 16.75);
    EXPECT_DOUBLE_EQ(b.whiskerLow, 10);
    EXPECT_DOUBLE_EQ(b.whiskerHigh, 18);  // 100 is beyond q3 + 1.5 IQR = 23.5
}

}  // namespace
}  // namespace tessera::eval
