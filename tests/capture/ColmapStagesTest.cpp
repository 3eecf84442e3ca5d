// COLMAP's log lines -> progress, and the command lines handed to COLMAP.
#include <gtest/gtest.h>

#include <algorithm>

#include "capture/ColmapStages.h"

using namespace tessera::capture;

TEST(ColmapStages, ParsesFeatureMatchingAndMapperProgress) {
    auto p = parseProgressLine("Processed file [3/8]");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->done, 3u);
    EXPECT_EQ(p->total, 8u);
    p = parseProgressLine("Matching block [2/3, 1/3] in 4.2s");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->done, 4u);
    EXPECT_EQ(p->total, 9u);
    p = parseProgressLine("Matching image [5/20] in 0.1s");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->done, 5u);
    p = parseProgressLine("Registering image #12 (7)");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->done, 7u);
    EXPECT_FALSE(parseProgressLine("Bundle adjustment report"));
    EXPECT_FALSE(parseProgressLine("  Features:        1579"));
}

TEST(ColmapStages, CommandLinesUseTheCpuAndTheChosenMatcher) {
    ColmapSettings s;
    s.database = "db.db";
    s.images = "imgs";
    s.sparseOut = "out";
    s.focalPixels = 500;
    s.width = 400;
    s.height = 300;
    auto has = [](const std::vector<std::string>& args, const std::string& flag, const std::string& value) {
        auto it = std::find(args.begin(), args.end(), flag);
        return it != args.end() && it + 1 != args.end() && *(it + 1) == value;
    };
    const auto fe = featureExtractorArgs(s);
    EXPECT_EQ(fe[1], "feature_extractor");
    EXPECT_TRUE(has(fe, "--SiftExtraction.use_gpu", "0"));
    EXPECT_TRUE(has(fe, "--ImageReader.camera_params", "500.000,200.000,150.000,0"));
    s.matcher = Matcher::Sequential;
    const auto m = matcherArgs(s);
    EXPECT_EQ(m[1], "sequential_matcher");
    EXPECT_TRUE(has(m, "--SiftMatching.use_gpu", "0"));
    EXPECT_TRUE(has(m, "--SequentialMatching.loop_detection", "0"));
    s.vocabTree = "tree.bin";  // loops closed with a vocabulary tree
    const auto loops = matcherArgs(s);
    EXPECT_TRUE(has(loops, "--SequentialMatching.loop_detection", "1"));
    EXPECT_TRUE(has(loops, "--SequentialMatching.vocab_tree_path", "tree.bin"));
    EXPECT_EQ(defaultMatcher(30), Matcher::Exhaustive);
    EXPECT_EQ(defaultMatcher(200), Matcher::Sequential);
    EXPECT_FALSE(matcherFromName("vocab"));
}
