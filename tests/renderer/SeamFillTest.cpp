// The seam fill's owners (tessera/frame/SeamFill.h): which neighbour's fringe holds each pixel.
#include <gtest/gtest.h>

#include <vector>

#include "tessera/frame/SeamFill.h"

namespace tessera::frame {
namespace {

// A width x height label map whose columns [0, split) are `left` and the rest `right`.
std::vector<uint32_t> twoColumns(uint32_t width, uint32_t height, uint32_t split, uint32_t left,
                                 uint32_t right) {
    std::vector<uint32_t> ids(size_t(width) * height);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) ids[size_t(y) * width + x] = x < split ? left : right;
    return ids;
}

TEST(SeamFill, NeighboursWithinTheRadiusAtSimilarDepthFringeIntoEachOther) {
    const uint32_t w = 10, h = 3;
    const auto ids = twoColumns(w, h, 5, 0, 1);
    const std::vector<float> depth{10.0f, 11.0f};  // within the tolerance of each other
    const auto owners = seamFillOwners(ids, w, h, depth, 2, 0.3);
    ASSERT_EQ(owners.size(), ids.size());
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const uint32_t o = owners[y * w + x];
            if (x == 3 || x == 4)
                EXPECT_EQ(o, 1u) << x << "," << y;  // the left's pixels next to the right
            else if (x == 5 || x == 6)
                EXPECT_EQ(o, 0u) << x << "," << y;
            else
                EXPECT_EQ(o, kNoSeamOwner) << x << "," << y;  // farther than the radius
        }
}

TEST(SeamFill, ANearerNeighbourDoesNotFringeOverWhatLiesBehindIt) {
    const uint32_t w = 10, h = 2;
    const auto ids = twoColumns(w, h, 5, 0, 1);
    const std::vector<float> depth{5.0f, 10.0f};  // 0 in front of 1, beyond the tolerance
    const auto owners = seamFillOwners(ids, w, h, depth, 2, 0.3);
    for (uint32_t y = 0; y < h; ++y) {
        // The background's fringe reaches under the foreground's edge ...
        EXPECT_EQ(owners[y * w + 3], 1u);
        EXPECT_EQ(owners[y * w + 4], 1u);
        // ... the foreground's does not grow over the background.
        EXPECT_EQ(owners[y * w + 5], kNoSeamOwner);
        EXPECT_EQ(owners[y * w + 6], kNoSeamOwner);
    }
    // The default tolerance: a neighbour only a little nearer draws no fringe over the owner
    // either, one a little farther does.
    const auto close = seamFillOwners(ids, w, h, std::vector<float>{10.0f, 10.5f});
    EXPECT_EQ(close[5], kNoSeamOwner);
    EXPECT_EQ(close[4], 1u);
    // With a tolerance that covers the step, both ways again.
    const auto loose = seamFillOwners(ids, w, h, depth, 2, 1.5);
    EXPECT_EQ(loose[5], 0u);
}

TEST(SeamFill, SuperpixelsWithoutDepthDrawNoFringeButTakeTheirNeighbours) {
    const uint32_t w = 10, h = 2;
    const auto ids = twoColumns(w, h, 5, 0, 1);
    const std::vector<float> depth{10.0f, 0.0f};  // 1 has no depth: never drawn
    const auto owners = seamFillOwners(ids, w, h, depth, 2, 0.3);
    EXPECT_EQ(owners[3], kNoSeamOwner);  // nothing of 1's is drawn into 0
    EXPECT_EQ(owners[4], kNoSeamOwner);
    EXPECT_EQ(owners[5], 0u);  // 0 draws into the hole next to it
    EXPECT_EQ(owners[6], 0u);
    EXPECT_EQ(owners[7], kNoSeamOwner);
    // An id without a depth entry counts as without depth.
    const auto unknown = seamFillOwners(twoColumns(w, h, 5, 0, 7), w, h, depth, 2, 0.3);
    EXPECT_EQ(unknown[5], 0u);
    EXPECT_EQ(unknown[4], kNoSeamOwner);
}

TEST(SeamFill, TheNearestNeighbourWins) {
    // Columns: 0 0 1 2 2 ; the pixel of 1 has 0 and 2 both at distance 1, the pixel (3) of 2
    // has 1 at distance 1 and 0 at distance 2.
    const uint32_t w = 5, h = 1;
    const std::vector<uint32_t> ids{0, 0, 1, 2, 2};
    const std::vector<float> depth{10.0f, 10.0f, 10.0f};
    const auto owners = seamFillOwners(ids, w, h, depth, 2, 0.3);
    EXPECT_EQ(owners[3], 1u);
    EXPECT_EQ(owners[1], 1u);
    EXPECT_EQ(owners[2], 0u);  // a tie goes to the first in scan order
    EXPECT_EQ(owners[0], 1u);  // distance 2
    EXPECT_EQ(owners[4], 1u);
}

TEST(SeamFill, OffOrMismatchedGivesNoOwner) {
    const auto ids = twoColumns(6, 2, 3, 0, 1);
    const std::vector<float> depth{10.0f, 10.0f};
    for (uint32_t o : seamFillOwners(ids, 6, 2, depth, 0, 0.3)) EXPECT_EQ(o, kNoSeamOwner);
    for (uint32_t o : seamFillOwners(ids, 5, 2, depth, 2, 0.3)) EXPECT_EQ(o, kNoSeamOwner);
}

}  // namespace
}  // namespace tessera::frame
