// The bake's schedule: what each decision reads, and when a view is read next.
#include <gtest/gtest.h>

#include "bake/BakeSchedule.h"

using tessera::baker::BakeSchedule;

TEST(BakeSchedule, NeedsAreTheViewAndItsNeighboursAndNextUseLooksAhead) {
    // 5 views on a line, each scored against its 2 nearest; decided in the order 4, 0, 2.
    const std::vector<std::vector<int>> neighbours{{1, 2}, {0, 2}, {1, 3}, {2, 4}, {2, 3}};
    const BakeSchedule schedule({4, 0, 2}, neighbours, 5);
    ASSERT_EQ(schedule.steps(), 3u);
    EXPECT_EQ(schedule.viewAt(0), 4u);
    EXPECT_EQ(schedule.needsOf(0), (std::vector<size_t>{2, 3, 4}));
    EXPECT_EQ(schedule.needsOf(1), (std::vector<size_t>{0, 1, 2}));
    EXPECT_EQ(schedule.needsOf(2), (std::vector<size_t>{1, 2, 3}));
    EXPECT_EQ(schedule.nextUse(2, 0), 0u);
    EXPECT_EQ(schedule.nextUse(3, 1), 2u);
    EXPECT_EQ(schedule.nextUse(4, 1), 3u);  // never again: steps()
    EXPECT_EQ(schedule.nextUse(0, 2), 3u);
    // View 4 is read by step 0 only; every view is read by some step here.
    EXPECT_EQ(schedule.neededViews(), (std::vector<size_t>{0, 1, 2, 3, 4}));
    // A shard's schedule: only view 0 decided, so view 3 and 4 are not needed.
    const BakeSchedule shard({0}, neighbours, 5);
    EXPECT_EQ(shard.neededViews(), (std::vector<size_t>{0, 1, 2}));
}
