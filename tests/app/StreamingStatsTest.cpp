#include "tessera/app/StreamingStats.h"

#include <gtest/gtest.h>

using tessera::app::StreamingStats;
using tessera::renderer::FrameStats;

TEST(StreamingStats, QuantilesAndDecodesOfAWalk) {
    StreamingStats s;
    EXPECT_EQ(s.quantileMs(0.5), 0.0);
    FrameStats f;
    // 10 frames of 10..100 ms; the loader's running decode count 2, 2, 3, 7, 7, ...
    const uint64_t decoded[] = {2, 2, 3, 7, 7, 7, 8, 8, 8, 9};
    for (int i = 0; i < 10; ++i) {
        f.viewsDecoded = decoded[i];
        f.decodedViews = i < 5 ? i + 1 : 3;
        f.residentViews = 2;
        f.hostBytesResident = uint64_t(i) * 1000000;
        s.add(10.0 * (10 - i), f);
    }
    EXPECT_EQ(s.frames(), 10u);
    EXPECT_EQ(s.quantileMs(0.5), 50.0);
    EXPECT_EQ(s.quantileMs(0.9), 90.0);
    EXPECT_EQ(s.quantileMs(1.0), 100.0);
    EXPECT_EQ(s.maxMs(), 100.0);
    EXPECT_EQ(s.decodes(), 9u);
    EXPECT_EQ(s.mostDecodesInAFrame(), 4);
    EXPECT_EQ(s.mostDecoded(), 5);
    EXPECT_EQ(s.mostResident(), 2);
    EXPECT_EQ(s.mostHostBytes(), 9000000u);
    const std::string line = s.summary(30);
    EXPECT_NE(line.find("median 50.0 ms"), std::string::npos) << line;
    // 9 decodes over 10 frames at 30 fps: a third of a second of path.
    EXPECT_NE(line.find("27.0 per second"), std::string::npos) << line;
}
