#include "stages/DepthSynthesis.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <opencv2/imgproc.hpp>

#include <random>

using namespace tessera::baker;

namespace {

// Left half red texture, right half blue texture.
cv::Mat twoRegionImage() {
    cv::Mat img(240, 320, CV_8UC3);
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> noise(-30, 30);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const int v = noise(rng);
            img.at<cv::Vec3b>(y, x) =
                x < 160 ? cv::Vec3b(40, 40, uchar(200 + v)) : cv::Vec3b(uchar(200 + v), 60, 40);
        }
    return img;
}

SuperpixelResult superpixelsOf(const cv::Mat& img) {
    SuperpixelOptions options;
    options.regionSize = 20;
    auto r = computeSuperpixels(img, options);
    EXPECT_TRUE(r.ok());
    return std::move(r).value();
}

// Real samples for every superpixel except the targets: depth from depthOf(superpixel).
template <class DepthOf>
DepthSampleResult samplesExcept(const SuperpixelResult& sp, const std::vector<int>& targets,
                                DepthOf depthOf) {
    DepthSampleResult r;
    r.samples.resize(sp.count());
    for (int id = 0; id < sp.count(); ++id) {
        if (std::find(targets.begin(), targets.end(), id) != targets.end()) continue;
        // Enough samples that only the chosen targets are targets (0.5 % of the pixels).
        const int count = std::max(5, sp.superpixels[id].pixelCount / 100 + 1);
        for (int k = 0; k < count; ++k)
            r.samples[id].push_back(DepthSample{sp.superpixels[id].centroid, depthOf(id),
                                                std::uint64_t(id * 10 + k), false});
    }
    for (const auto& list : r.samples) r.medianDepth.push_back(medianDepth(list));
    return r;
}

}  // namespace

TEST(DepthSynthesis, CopiesDepthFromTheRegionOfTheSameAppearance) {
    const SuperpixelResult sp = superpixelsOf(twoRegionImage());
    const int red = sp.labels.at<int>(120, 60), blue = sp.labels.at<int>(120, 260);
    const auto samples = samplesExcept(
        sp, {red, blue}, [&](int id) { return sp.superpixels[id].centroid.x() < 160 ? 2.0 : 8.0; });
    auto r = synthesiseDepth(sp, samples);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->counts.targets, 2u);
    for (auto [id, depth] : {std::pair{red, 2.0}, std::pair{blue, 8.0}}) {
        ASSERT_EQ(r->status[id], SynthesisStatus::Synthesised);
        const auto& syn = r->synthetic[id];
        EXPECT_GE(syn.size(), 15u);
        for (const DepthSample& s : syn) {
            EXPECT_TRUE(s.synthetic);
            EXPECT_EQ(s.pointId, kSyntheticPointId);
            EXPECT_NEAR(s.depth, depth, 0.05 * depth);
            // Inside the target's mask.
            EXPECT_EQ(sp.labels.at<int>(int(s.pixel.y()), int(s.pixel.x())), id);
        }
        for (size_t a = 0; a < syn.size(); ++a)  // distinct positions
            for (size_t b = a + 1; b < syn.size(); ++b) EXPECT_NE(syn[a].pixel, syn[b].pixel);
        for (int src : r->sources[id]) {
            ASSERT_GE(src, 0);
            EXPECT_EQ(sp.superpixels[src].centroid.x() < 160, id == red);
        }
    }
    for (int id = 0; id < sp.count(); ++id)
        if (id != red && id != blue) {
            EXPECT_TRUE(r->synthetic[id].empty());
        }
}

TEST(DepthSynthesis, LeavesATargetWithDisagreeingSourcesWithoutDepth) {
    const SuperpixelResult sp = superpixelsOf(twoRegionImage());
    const int target = sp.labels.at<int>(120, 260);
    const auto uniform = samplesExcept(sp, {target}, [](int) { return 4.0; });
    auto first = synthesiseDepth(sp, uniform);
    ASSERT_TRUE(first.ok());
    ASSERT_EQ(first->status[target], SynthesisStatus::Synthesised);
    // The sources depend on appearance only: moving one of them far away makes them disagree.
    const int moved = first->sources[target][1];
    const auto split =
        samplesExcept(sp, {target}, [&](int id) { return id == moved ? 20.0 : 4.0; });
    auto second = synthesiseDepth(sp, split);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->sources[target], first->sources[target]);
    EXPECT_EQ(second->status[target], SynthesisStatus::Inconsistent);
    EXPECT_TRUE(second->synthetic[target].empty());
    EXPECT_EQ(second->counts.inconsistent, 1u);

    DepthSynthesisOptions tolerant;
    tolerant.maxInverseDepthRatio = 6.0;  // 1/4 vs 1/20: ratio 5
    auto third = synthesiseDepth(sp, split, tolerant);
    ASSERT_TRUE(third.ok());
    EXPECT_EQ(third->status[target], SynthesisStatus::Synthesised);
}

TEST(DepthSynthesis, SameOutputWithOneThreadOrMany) {
    const SuperpixelResult sp = superpixelsOf(twoRegionImage());
    // Only every third superpixel has samples: many targets.
    DepthSampleResult samples = samplesExcept(sp, {}, [&](int id) { return 1.0 + id % 7; });
    for (int id = 0; id < sp.count(); ++id)
        if (id % 3 != 0) samples.samples[id].clear();
    samples.medianDepth.clear();
    for (const auto& list : samples.samples) samples.medianDepth.push_back(medianDepth(list));
    auto many = synthesiseDepth(sp, samples);
    ASSERT_TRUE(many.ok());
    tbb::task_arena single(1);
    auto one = single.execute([&] { return synthesiseDepth(sp, samples); });
    ASSERT_TRUE(one.ok());
    EXPECT_GT(many->counts.targets, static_cast<uint64_t>(sp.count() / 2));
    EXPECT_EQ(many->status, one->status);
    EXPECT_EQ(many->sources, one->sources);
    for (int id = 0; id < sp.count(); ++id) {
        ASSERT_EQ(many->synthetic[id].size(), one->synthetic[id].size());
        for (size_t k = 0; k < many->synthetic[id].size(); ++k) {
            EXPECT_EQ(many->synthetic[id][k].pixel, one->synthetic[id][k].pixel);
            EXPECT_EQ(many->synthetic[id][k].depth, one->synthetic[id][k].depth);
        }
    }
}

TEST(DepthSynthesis, GivesBrightUnreachableTopSuperpixelsAFarSkyDepth) {
    // Grey-white sky band on top, red texture below; only the red part has samples.
    cv::Mat img = twoRegionImage();
    cv::rectangle(img, {0, 0}, {320, 60}, {235, 225, 215}, cv::FILLED);
    const SuperpixelResult sp = superpixelsOf(img);
    std::vector<int> skyIds;
    for (int id = 0; id < sp.count(); ++id)
        if (sp.superpixels[id].y1 <= 60) skyIds.push_back(id);
    ASSERT_FALSE(skyIds.empty());
    const auto samples = samplesExcept(sp, skyIds, [](int) { return 3.0; });
    DepthSynthesisOptions options;
    options.maxSearchNodes = 1;  // no search beyond the target itself: no sources
    auto r = synthesiseDepth(sp, samples, options);
    ASSERT_TRUE(r.ok());
    const int top = sp.labels.at<int>(0, 100);
    ASSERT_EQ(r->status[top], SynthesisStatus::Sky);
    ASSERT_FALSE(r->synthetic[top].empty());
    EXPECT_NEAR(r->synthetic[top][0].depth, 30.0, 1e-9);  // 10 x the 95th percentile depth
    options.skyEnabled = false;
    auto off = synthesiseDepth(sp, samples, options);
    ASSERT_TRUE(off.ok());
    EXPECT_EQ(off->status[top], SynthesisStatus::NoSources);
    EXPECT_TRUE(off->synthetic[top].empty());
}

TEST(DepthSynthesis, AViewWithoutPointsGetsNoDepth) {
    const SuperpixelResult sp = superpixelsOf(twoRegionImage());
    const auto none = samplesExcept(sp, {}, [](int) { return 1.0; });
    DepthSampleResult empty = none;
    for (auto& list : empty.samples) list.clear();
    for (auto& m : empty.medianDepth) m = medianDepth({});
    auto r = synthesiseDepth(sp, empty);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->counts.targets, static_cast<uint64_t>(sp.count()));
    EXPECT_EQ(r->counts.noSources, static_cast<uint64_t>(sp.count()));
    for (const auto& list : r->synthetic) EXPECT_TRUE(list.empty());
}

TEST(DepthSynthesis, RejectsMismatchedSamples) {
    const SuperpixelResult sp = superpixelsOf(twoRegionImage());
    DepthSampleResult samples;
    samples.samples.resize(3);
    samples.medianDepth.resize(3);
    auto r = synthesiseDepth(sp, samples);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("sample lists"), std::string::npos);
}
