#include "stages/Superpixels.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <numeric>
#include <random>

#include "support/SanitizerRun.h"

using namespace tessera::baker;

namespace {

// Coloured shapes over a noisy background: enough structure for SLIC to follow.
cv::Mat testImage() {
    cv::Mat img(240, 320, CV_8UC3);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> noise(0, 40);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x)
            img.at<cv::Vec3b>(y, x) =
                cv::Vec3b(uchar(100 + noise(rng)), uchar(120 + noise(rng)), uchar(90 + noise(rng)));
    cv::circle(img, {100, 120}, 60, {30, 30, 220}, cv::FILLED);
    cv::rectangle(img, {180, 40}, {300, 200}, {220, 60, 20}, cv::FILLED);
    cv::line(img, {0, 230}, {320, 150}, {20, 220, 220}, 9);
    return img;
}

}  // namespace

TEST(Superpixels, IdsAreCompactAndEveryIdHasPixels) {
    SuperpixelOptions options;
    options.regionSize = 16;
    auto result = computeSuperpixels(testImage(), options);
    ASSERT_TRUE(result.ok()) << result.error().message;
    const SuperpixelResult& r = *result;
    ASSERT_GT(r.count(), 100);
    ASSERT_EQ(r.labels.type(), CV_32S);
    std::vector<int> pixels(r.count(), 0);
    int expectedNext = 0;  // raster-order numbering: a new id is always the next one
    for (int y = 0; y < r.labels.rows; ++y)
        for (int x = 0; x < r.labels.cols; ++x) {
            const int id = r.labels.at<int>(y, x);
            ASSERT_GE(id, 0);
            ASSERT_LT(id, r.count());
            if (pixels[id] == 0) {
                EXPECT_EQ(id, expectedNext++);
            }
            ++pixels[id];
            const Superpixel& s = r.superpixels[id];
            EXPECT_TRUE(x >= s.x0 && x < s.x1 && y >= s.y0 && y < s.y1);
        }
    for (int id = 0; id < r.count(); ++id) {
        EXPECT_GT(pixels[id], 0);
        EXPECT_EQ(pixels[id], r.superpixels[id].pixelCount);
    }
    EXPECT_EQ(std::accumulate(pixels.begin(), pixels.end(), 0), 240 * 320);
}

TEST(Superpixels, AdjacencyIsSymmetricSortedAndMatchesPixels) {
    auto result = computeSuperpixels(testImage(), {});
    ASSERT_TRUE(result.ok());
    const SuperpixelResult& r = *result;
    for (int a = 0; a < r.count(); ++a) {
        const auto& list = r.neighbours[a];
        EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
        EXPECT_TRUE(std::adjacent_find(list.begin(), list.end()) == list.end());
        for (int b : list) {
            EXPECT_NE(a, b);
            const auto& back = r.neighbours[b];
            EXPECT_TRUE(std::binary_search(back.begin(), back.end(), a)) << a << " " << b;
        }
    }
    // Every pair of 4-adjacent pixels with different labels is an edge.
    for (int y = 0; y + 1 < r.labels.rows; ++y)
        for (int x = 0; x + 1 < r.labels.cols; ++x) {
            const int a = r.labels.at<int>(y, x);
            for (int b : {r.labels.at<int>(y, x + 1), r.labels.at<int>(y + 1, x)})
                if (a != b) {
                    ASSERT_TRUE(
                        std::binary_search(r.neighbours[a].begin(), r.neighbours[a].end(), b));
                }
        }
}

TEST(Superpixels, HistogramsSumToOneAndColoursAreLab) {
    auto result = computeSuperpixels(testImage(), {});
    ASSERT_TRUE(result.ok());
    for (const Superpixel& s : result->superpixels) {
        EXPECT_NEAR(std::accumulate(s.histogram.begin(), s.histogram.end(), 0.0), 1.0, 1e-5);
        EXPECT_GE(s.meanLab.x(), 0.0f);
        EXPECT_LE(s.meanLab.x(), 100.0f);
        EXPECT_NEAR(chi2(s.histogram, s.histogram), 0.0f, 1e-6);
    }
    // The pixel at the red disc's centre lies in a superpixel that is red in Lab (a* > 0).
    const int id = result->labels.at<int>(120, 100);
    EXPECT_GT(result->superpixels[id].meanLab.y(), 30.0f);
    EXPECT_NEAR(result->superpixels[id].centroid.x(), 100, 20);
}

TEST(Superpixels, Chi2OfDisjointHistogramsIsTwo) {
    LabHistogram a{}, b{};
    a[0] = a[20] = a[40] = 1.0f / 3;
    b[1] = b[21] = b[41] = 1.0f / 3;
    EXPECT_NEAR(chi2(a, b), 2.0f, 1e-6);
    EXPECT_FLOAT_EQ(chi2(a, b), chi2(b, a));
}

TEST(Superpixels, DeterministicRunToRun) {
    const cv::Mat img = testImage();
    // Under the sanitizers (support/SanitizerRun.h) each algorithm runs twice, not three
    // times: the repeat takes no path the second run did not.
    const int repeats = tessera::test::sanitizerRun() ? 1 : 2;
    for (SlicAlgorithm algorithm :
         {SlicAlgorithm::Slic, SlicAlgorithm::Slico, SlicAlgorithm::Mslic}) {
        SuperpixelOptions options;
        options.algorithm = algorithm;
        auto first = computeSuperpixels(img, options);
        ASSERT_TRUE(first.ok());
        for (int run = 0; run < repeats; ++run) {
            auto again = computeSuperpixels(img, options);
            ASSERT_TRUE(again.ok());
            ASSERT_EQ(cv::countNonZero(first->labels != again->labels), 0)
                << "algorithm " << int(algorithm) << " run " << run;
            ASSERT_EQ(first->neighbours, again->neighbours);
        }
    }
}

TEST(Superpixels, SameLabelsWithOneThreadOrMany) {
    // OpenCV's SLIC runs its loops in parallel: its output must not depend on the threads.
    const cv::Mat img = testImage();
    auto many = computeSuperpixels(img, {});
    ASSERT_TRUE(many.ok());
    const int previous = cv::getNumThreads();
    cv::setNumThreads(1);
    auto one = computeSuperpixels(img, {});
    cv::setNumThreads(previous);
    ASSERT_TRUE(one.ok());
    EXPECT_EQ(cv::countNonZero(many->labels != one->labels), 0);
    EXPECT_EQ(many->neighbours, one->neighbours);
}

TEST(Superpixels, RejectsBadInput) {
    EXPECT_FALSE(computeSuperpixels(cv::Mat(), {}).ok());
    EXPECT_FALSE(computeSuperpixels(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {}).ok());
    SuperpixelOptions bad;
    bad.regionSize = 0;
    auto r = computeSuperpixels(testImage(), bad);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("region size"), std::string::npos);
}
