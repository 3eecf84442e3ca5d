// The frame-time history behind the panel's FPS readout and graph.
#include <gtest/gtest.h>

#include "tessera/ui/FrameTimeGraph.h"

namespace tessera::ui {
namespace {

TEST(FrameTimeGraph, KeepsTheLastSamplesOldestFirst) {
    FrameTimeGraph graph(4);
    EXPECT_EQ(graph.size(), 0u);
    EXPECT_EQ(graph.fps(), 0);
    for (int i = 1; i <= 6; ++i) graph.add(i);
    EXPECT_EQ(graph.size(), 4u);
    EXPECT_EQ(graph.samples(), (std::vector<float>{3, 4, 5, 6}));
    EXPECT_DOUBLE_EQ(graph.meanMs(), 4.5);
    EXPECT_DOUBLE_EQ(graph.maxMs(), 6);
    EXPECT_NEAR(graph.fps(), 1000.0 / 4.5, 1e-9);
}

}  // namespace
}  // namespace tessera::ui
