#include "tessera/ui/DynamicResolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using tessera::ui::DynamicResolution;
using tessera::ui::DynamicResolutionOptions;

namespace {

// A renderer whose frame time is proportional to its pixels, with some noise.
struct FakeFrames {
    double fullMs;
    double noise = 0;
    std::mt19937 rng{1};
    double at(double scale) {
        std::uniform_real_distribution<double> u(-noise, noise);
        return fullMs * scale * scale * (1 + u(rng));
    }
};

// Runs `frames` frames; returns how many times the scale changed in the last `tail`.
int run(DynamicResolution& d, FakeFrames& f, int frames, bool moving, int tail = 0) {
    int changes = 0;
    for (int i = 0; i < frames; ++i) {
        const double before = d.scale();
        d.update(f.at(d.scale()), moving);
        if (i >= frames - tail && d.scale() != before) ++changes;
    }
    return changes;
}

}  // namespace

TEST(DynamicResolution, SettlesAtTheLargestScaleThatHoldsTheTarget) {
    DynamicResolution d;  // 30 fps: 33.3 ms
    FakeFrames slow{100};  // 100 ms at full size, as lavapipe at 720p
    EXPECT_EQ(run(d, slow, 300, true, 200), 0) << "still changing after 100 frames";
    // 0.5 gives 25 ms; 0.625 would give 39 ms, over the target.
    EXPECT_DOUBLE_EQ(d.scale(), 0.5);
    EXPECT_LE(slow.at(d.scale()), 1000.0 / 30);

    DynamicResolution fast;
    FakeFrames quick{10};
    run(fast, quick, 100, true);
    EXPECT_DOUBLE_EQ(fast.scale(), 1.0);

    // Too slow even at the smallest scale: it stays there.
    DynamicResolution floor;
    FakeFrames hopeless{5000};
    run(floor, hopeless, 200, true);
    EXPECT_DOUBLE_EQ(floor.scale(), 0.25);
}

TEST(DynamicResolution, NoisyFrameTimesDoNotMakeItOscillate) {
    DynamicResolution d;
    FakeFrames noisy{100, 0.25};
    run(d, noisy, 100, true);
    const double settled = d.scale();
    EXPECT_LE(run(d, noisy, 400, true, 400), 2);
    EXPECT_NEAR(d.scale(), settled, 0.125 + 1e-9);
}

TEST(DynamicResolution, RefinesToFullSizeWhenTheCameraStops) {
    DynamicResolutionOptions o;
    DynamicResolution d(o);
    FakeFrames slow{100};
    run(d, slow, 100, true);
    ASSERT_DOUBLE_EQ(d.scale(), 0.5);
    EXPECT_FALSE(d.refining());
    // Still: after stillFrames it steps up, one step per settleFrames, to 1.
    run(d, slow, o.stillFrames + 4 * o.settleFrames + 1, false);
    EXPECT_TRUE(d.refining());
    EXPECT_DOUBLE_EQ(d.scale(), 1.0);
    // Moving again: back to what holds the rate.
    run(d, slow, 100, true);
    EXPECT_DOUBLE_EQ(d.scale(), 0.5);
}

TEST(DynamicResolution, DisabledIsFullSizeAndBadTimesAreIgnored) {
    DynamicResolution off({}, false);
    FakeFrames slow{100};
    run(off, slow, 100, true);
    EXPECT_DOUBLE_EQ(off.scale(), 1.0);
    DynamicResolution d;
    d.update(NAN, true);
    d.update(-5, true);
    d.update(INFINITY, true);
    EXPECT_DOUBLE_EQ(d.scale(), 1.0);
    EXPECT_EQ(d.smoothedMs(), 0.0);
    EXPECT_EQ(DynamicResolution::scaled(1280, 0.5), 640);
    EXPECT_EQ(DynamicResolution::scaled(3, 0.01), 1);
}
