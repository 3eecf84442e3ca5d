#include "tessera/ibr/ViewIndex.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tessera::ibr;
using Eigen::Vector3d;

namespace {

// A street of cameras with what real captures and hostile packages hold: clusters, exact
// duplicates (a camera that stood still), views facing away, and non-finite poses.
std::vector<ViewPose> street(size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<ViewPose> views;
    for (size_t i = 0; i < n; ++i) {
        ViewPose p;
        p.centre = Vector3d(0.25 * double(i) + 0.1 * u(rng), 0.3 * u(rng), 0.2 * u(rng));
        p.forward = Vector3d(0.4 * u(rng), 0.2 * u(rng), 1).normalized();
        if (i % 17 == 3) p.forward = -p.forward;                           // facing away
        if (i % 23 == 5 && i > 0) p.centre = views[i - 1].centre;          // duplicate
        if (i % 97 == 11) p.centre.x() = NAN;                              // hostile
        if (i % 89 == 7) p.forward = Vector3d(INFINITY, 0, 0);
        views.push_back(p);
    }
    return views;
}

}  // namespace

TEST(ViewIndex, SelectsExactlyWhatTheScanSelects) {
    std::mt19937 rng(7);
    const auto views = street(600, rng);
    const ViewIndex index(views);
    ASSERT_EQ(index.size(), views.size());
    std::uniform_real_distribution<double> along(-5, 160), u(-1, 1);
    int compared = 0;
    for (int trial = 0; trial < 400; ++trial) {
        ViewPose novel{Vector3d(along(rng), 2 * u(rng), u(rng)),
                       Vector3d(u(rng), 0.5 * u(rng), 1).normalized()};
        if (trial % 50 == 0) novel.centre = views[size_t(trial)].centre;  // on a view: ties
        ViewSelectionOptions options;
        options.count = 1 + trial % 6;
        options.distanceScale = trial % 3 == 0 ? 0.25 : 1.7;
        options.angleWeight = trial % 4 == 0 ? 0.0 : 2.0;
        options.maxAngleDegrees = trial % 5 == 0 ? 20.0 : 90.0;
        EXPECT_EQ(index.select(novel, options), selectViews(novel, views, options)) << "trial " << trial;
        // Restricted to some views, as the renderer skips views that failed to load.
        auto usable = [](int v) { return v % 3 != 1; };
        std::vector<ViewPose> subset;
        std::vector<int> ids;
        for (size_t v = 0; v < views.size(); ++v)
            if (usable(int(v))) subset.push_back(views[v]), ids.push_back(int(v));
        std::vector<int> expected;
        for (int i : selectViews(novel, subset, options)) expected.push_back(ids[size_t(i)]);
        EXPECT_EQ(index.select(novel, options, usable), expected) << "trial " << trial;
        ++compared;
    }
    EXPECT_EQ(compared, 400);
}

TEST(ViewIndex, FarAwayAndDegenerateQueries) {
    std::mt19937 rng(3);
    const auto views = street(50, rng);
    const ViewIndex index(views);
    ViewSelectionOptions options;
    // Far from every view: the search widens until it has looked at all of them.
    const ViewPose far{Vector3d(1e6, 0, 0), Vector3d::UnitZ()};
    EXPECT_EQ(index.select(far, options), selectViews(far, views, options));
    EXPECT_EQ(index.select(far, options).size(), 4u);
    // Every view filtered out, or a novel camera with a non-finite centre: nothing.
    EXPECT_TRUE(index.select(far, options, [](int) { return false; }).empty());
    const ViewPose bad{Vector3d(NAN, 0, 0), Vector3d::UnitZ()};
    EXPECT_TRUE(index.select(bad, options).empty());
    EXPECT_TRUE(selectViews(bad, views, options).empty());
    options.count = 0;
    EXPECT_TRUE(index.select(far, options).empty());
    // An empty index, and one whose views are all unusable.
    EXPECT_TRUE(ViewIndex().select(far, {}).empty());
    const std::vector<ViewPose> nans(3, ViewPose{Vector3d(NAN, NAN, NAN), Vector3d::UnitZ()});
    EXPECT_TRUE(ViewIndex(nans).select(far, {}).empty());
}

TEST(ViewIndex, MedianSpacingIsTheScansMedian) {
    for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(3), size_t(40), size_t(333)}) {
        std::mt19937 rng{static_cast<unsigned>(n)};
        const auto views = street(n, rng);
        EXPECT_EQ(ViewIndex(views).medianSpacing(), medianCameraSpacing(views)) << n << " views";
    }
    // All centres the same: no spacing to measure, 1 as the scan says.
    const std::vector<ViewPose> same(5, ViewPose{Vector3d(1, 2, 3), Vector3d::UnitZ()});
    EXPECT_EQ(ViewIndex(same).medianSpacing(), 1.0);
    EXPECT_EQ(medianCameraSpacing(same), 1.0);
}

TEST(ViewIndex, StaysValidWhenMoved) {
    std::mt19937 rng(5);
    const auto views = street(80, rng);
    ViewIndex moved;
    {
        ViewIndex built(views);
        moved = std::move(built);  // `built` dies here: the tree must not point into it
    }
    ViewIndex constructed(std::move(moved));
    const ViewPose novel{Vector3d(7.3, 0.1, 0), Vector3d::UnitZ()};
    EXPECT_EQ(constructed.select(novel, {}), selectViews(novel, views, {}));
    EXPECT_EQ(constructed.medianSpacing(), medianCameraSpacing(views));
}
