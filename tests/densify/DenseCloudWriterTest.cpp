// The dense cloud is streamed to disk: what the baker reads back must be what was added,
// over many flushes, and a writer that is not finished leaves nothing behind.
#include <gtest/gtest.h>

#include <cmath>

#include "densify/DenseCloudWriter.h"
#include "densify/ErrorHistogram.h"
#include "import/DensePoints.h"
#include "DensifyFixture.h"

namespace fs = std::filesystem;
using namespace tessera;
using namespace tessera::densify;

namespace {

FusedPoint pointNumber(uint32_t i) {
    FusedPoint p;
    p.position = Eigen::Vector3f(static_cast<float>(i), 0.5f * static_cast<float>(i % 97), -1.0f);
    p.rgb = {static_cast<uint8_t>(i), static_cast<uint8_t>(i >> 8), 7};
    for (uint32_t v = 0; v < 1 + i % 5; ++v) p.visibleIn.push_back(v * 3 + i % 3);
    return p;
}

}  // namespace

TEST(DenseCloudWriter, StreamsManyMegabytesAndReadsBackWhatWasAdded) {
    const fs::path ply = test::scratch("cloud-writer") / "points.ply";
    constexpr uint32_t kPoints = 200000;  // 3 MB of vertices, 3.2 MB of visibility: several flushes
    {
        auto writer = DenseCloudWriter::create(ply);
        ASSERT_TRUE(writer.ok()) << writer.error().message;
        for (uint32_t i = 0; i < kPoints; ++i) writer->add(pointNumber(i));
        EXPECT_EQ(writer->points(), kPoints);
        ASSERT_TRUE(writer->finish().ok());
    }
    const auto read = baker::readDensePoints(ply);
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_EQ(read->size(), kPoints);
    for (uint32_t i = 0; i < kPoints; i += 997) {
        const FusedPoint p = pointNumber(i);
        EXPECT_EQ((*read)[i].position, p.position.cast<double>()) << i;
        EXPECT_EQ((*read)[i].visibleIn, p.visibleIn) << i;
    }
    // The one-call form writes the same bytes (here: leaves the files as they are).
    std::vector<FusedPoint> all;
    for (uint32_t i = 0; i < kPoints; ++i) all.push_back(pointNumber(i));
    const auto before = fs::last_write_time(ply);
    ASSERT_TRUE(writeDenseCloud(ply, all).ok());
    EXPECT_EQ(fs::last_write_time(ply), before);
    EXPECT_EQ(std::distance(fs::directory_iterator(ply.parent_path()), fs::directory_iterator{}), 2);
}

TEST(DenseCloudWriter, AnUnfinishedWriterLeavesNothing) {
    const fs::path dir = test::scratch("cloud-writer-unfinished");
    {
        auto writer = DenseCloudWriter::create(dir / "points.ply");
        ASSERT_TRUE(writer.ok()) << writer.error().message;
        for (uint32_t i = 0; i < 100000; ++i) writer->add(pointNumber(i));
    }  // an error in the fusion: the writer goes out of scope unfinished
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(ErrorHistogram, MedianToHalfABinWhateverTheCount) {
    ErrorHistogram h(0.01, 1.0);
    EXPECT_EQ(h.median(), 0.0);
    for (double e : {0.5034, 0.1071, 0.3012}) h.add(e);
    EXPECT_NEAR(h.median(), 0.3012, 0.005);
    h.add(0.9);  // even count: the upper middle one, as nth_element at size / 2
    EXPECT_NEAR(h.median(), 0.5034, 0.005);
    for (int i = 0; i < 10; ++i) h.add(5.0);  // beyond the range: the range
    EXPECT_EQ(h.median(), 1.0);
    ErrorHistogram n(0.01, 1.0);
    n.add(-1.0), n.add(std::nan(""));  // counted as 0
    EXPECT_EQ(n.count(), 2u);
    EXPECT_NEAR(n.median(), 0.005, 1e-12);
}
