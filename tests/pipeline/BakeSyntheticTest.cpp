// The bake on the synthetic street, judged against its ground truth (not its labels).
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <iostream>
#include <vector>

#include "PipelineTestUtil.h"
#include "bake/Bake.h"
#include "support/SanitizerRun.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"
#include "tessera/format/PackageReader.h"

using namespace tessera;
using namespace tessera::baker;
namespace fs = std::filesystem;

namespace {

struct Baked {
    fs::path package;
    BakeReport report;
};

const Baked& bakedSynthetic() {
    static const Baked baked = [] {
        Progress::setQuiet(true);
        Baked b;
        b.package = pipeline_test::scratch("bake-synthetic") / "scene.tpk";
        auto report = bakeCapture(pipeline_test::smallSyntheticCapture(), b.package, BakeOptions{});
        if (!report) throw std::runtime_error(report.error().message);
        b.report = std::move(report).value();
        return b;
    }();
    return baked;
}

int classIndex(const char* name) {
    for (int c = 0; c < kGroundTruthClassCount; ++c)
        if (std::string(kGroundTruthClassNames[static_cast<size_t>(c)]) == name) return c;
    return -1;
}

}  // namespace

TEST(BakeSynthetic, PackageHoldsEveryViewAndTheTestCameras) {
    const Baked& b = bakedSynthetic();
    auto reader = format::PackageReader::open(b.package);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    ASSERT_EQ(reader->viewCount(), 8u);
    auto meta = reader->metadata();
    ASSERT_TRUE(meta.ok());
    EXPECT_EQ((*meta)["test_cameras"].size(), 3u);
    EXPECT_TRUE((*meta)["ground_truth"].get<bool>());
    for (uint32_t v = 0; v < reader->viewCount(); ++v) {
        auto sp = reader->superpixels(v);
        auto labels = reader->labels(v);
        auto map = reader->labelMap(v);
        auto meshes = reader->warpMeshes(v);
        auto terms = reader->likelihoodTerms(v);
        ASSERT_TRUE(sp.ok() && labels.ok() && map.ok() && meshes.ok() && terms.ok());
        EXPECT_EQ(sp->size(), labels->size());
        EXPECT_GT(sp->size(), 100u);
        EXPECT_FALSE(terms->empty());
        size_t planes = 0;
        for (const auto& r : *sp) planes += (r.flags & format::kSuperpixelHasPlane) != 0;
        EXPECT_GT(planes, sp->size() / 10);  // the street is largely planar and textured
        // The default MESH prior is 0: MESH is not scored, so no term holds a MESH value.
        const size_t mesh = static_cast<size_t>(labelIndex(Label::Mesh));
        size_t scored = 0;
        for (const auto& t : *terms) scored += t.logGeom[mesh] != 0 || t.logPhoto[mesh] != 0;
        EXPECT_EQ(scored, 0u);
        for (const auto& r : *sp) EXPECT_LE(r.likelihood[mesh].logPosterior, -1e30f);  // impossible: the floor Pack stores
        // 1.2 photo-consistency: FPLAN is measured wherever targets were evaluated (unless
        // every pixel landed outside them), MESH nowhere (not scored). The street's geometry
        // explains most of its photos: the typical superpixel is a few levels off, the worst
        // tenth (foliage, the glossy car, depth edges) far more.
        const size_t fplan = static_cast<size_t>(labelIndex(Label::FPlan));
        size_t withTargets = 0;
        std::vector<double> rms;
        for (const auto& r : *sp) {
            EXPECT_EQ(r.photoError[mesh], format::kPhotoErrorUnknown);
            if (r.targetViewsEvaluated == 0 || (r.flags & format::kSuperpixelNoDepth)) continue;
            ++withTargets;
            if (r.photoError[fplan] != format::kPhotoErrorUnknown)
                rms.push_back(format::decodePhotoError(r.photoError[fplan]));
        }
        EXPECT_GE(rms.size() * 100, withTargets * 95);
        ASSERT_FALSE(rms.empty());
        std::sort(rms.begin(), rms.end());
        EXPECT_LT(rms[rms.size() / 2], 0.05);
        EXPECT_GT(rms[rms.size() * 9 / 10], 2 * rms[rms.size() / 2]);
    }
    auto stats = reader->labelStatistics();
    ASSERT_TRUE(stats.ok());
    EXPECT_EQ(stats->size(), 8u);
}

TEST(BakeSynthetic, SlantedPlanesArePlanFoliageAndGlossyAreNot) {
    const Baked& b = bakedSynthetic();
    ASSERT_TRUE(b.report.confusion.has_value());
    const LabelConfusion& c = *b.report.confusion;
    std::cout << c.format();
    // Textured slanted planes and facades: mostly on their true surface, PLAN or MESH (a
    // depth grid of a plane is that plane).
    for (const char* cls : {"slanted", "facade"}) {
        const int i = classIndex(cls);
        const double onSurface = c.fraction(i, Label::Plan) + c.fraction(i, Label::Mesh);
        EXPECT_GT(onSurface, 0.5) << cls;
        EXPECT_GT(onSurface, c.fraction(i, Label::SWarp)) << cls;
    }
    // Poorly reconstructed foliage and the glossy car: hardly ever PLAN. The car, whose
    // reflections give no real points, is mostly SWARP or FPLAN with synthetic depth;
    // foliage has a few real points per superpixel, which are its depth (synthesis only
    // fills superpixels without any), so it is mostly FPLAN at them.
    for (const char* cls : {"foliage", "glossy"}) {
        const int i = classIndex(cls);
        uint64_t total = 0;
        for (auto n : c.counts[static_cast<size_t>(i)]) total += n;
        ASSERT_GT(total, 20u) << cls;
        EXPECT_LT(c.fraction(i, Label::Plan), 0.1) << cls;
    }
    {
        const int i = classIndex("glossy");
        uint64_t total = 0;
        for (auto n : c.counts[static_cast<size_t>(i)]) total += n;
        const double swarpOrSynthetic =
            c.fraction(i, Label::SWarp) + static_cast<double>(c.fplanSynthetic[static_cast<size_t>(i)]) / total;
        EXPECT_GT(swarpOrSynthetic, 0.5);
    }
    // Overall, the methods without a per-frame solve carry most superpixels (the paper's
    // planar ones: 70-90 %; MESH is drawn the same way).
    uint64_t planar = 0, all = 0;
    for (const auto& counts : b.report.labelCounts) {
        planar += counts[0] + counts[1] + counts[3];
        all += counts[0] + counts[1] + counts[2] + counts[3];
    }
    EXPECT_GT(static_cast<double>(planar) / all, 0.6);
}

// A comparison over thread counts: in the Release suite only (support/SanitizerRun.h); the
// run under the sanitizers bakes this capture once, with every thread.
TEST(BakeSynthetic, ByteIdenticalWhateverTheThreadCount) {
    if (tessera::test::sanitizerRun())
        GTEST_SKIP() << "under the sanitizers: the bake with every thread only; the Release suite compares";
    const Baked& b = bakedSynthetic();
    fs::path one = pipeline_test::scratch("bake-threads") / "one.tpk";
    {
        tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        auto report = bakeCapture(pipeline_test::smallSyntheticCapture(), one, BakeOptions{});
        ASSERT_TRUE(report.ok()) << report.error().message;
    }
    auto a = readFile(b.package);
    auto c = readFile(one);
    ASSERT_TRUE(a.ok() && c.ok());
    EXPECT_EQ(a->size(), c->size());
    EXPECT_TRUE(*a == *c);
}

TEST(BakeSynthetic, ReportHasEveryStage) {
    const Baked& b = bakedSynthetic();
    std::vector<std::string> stages;
    for (const auto& s : b.report.stages) stages.push_back(s.stage);
    EXPECT_EQ(stages, (std::vector<std::string>{"import", "superpixels", "depth samples", "depth synthesis",
                                                "geometry", "selection", "pack"}));
    EXPECT_GT(b.report.packageBytes, 0u);
    const std::string table = formatLabelTable(b.report.labelCounts);
    EXPECT_NE(table.find("FPLAN"), std::string::npos);
    EXPECT_NE(table.find("±"), std::string::npos);
}

// The report says, per baked view, what depth synthesis did: every superpixel of the view
// counted (those the labels count), the targets' outcomes adding up to the targets; on the
// sparse synthetic capture some superpixels have no SfM point and get depth.
TEST(BakeSynthetic, ReportCountsWhatDepthSynthesisDid) {
    const Baked& b = bakedSynthetic();
    ASSERT_EQ(b.report.synthesis.size(), b.report.labelCounts.size());
    SynthesisCounts all;
    for (size_t v = 0; v < b.report.synthesis.size(); ++v) {
        const SynthesisCounts& c = b.report.synthesis[v];
        uint64_t labelled = 0;
        for (uint32_t n : b.report.labelCounts[v]) labelled += n;
        EXPECT_EQ(c.superpixels, labelled) << b.report.viewNames[v];
        EXPECT_LE(c.targets, c.superpixels) << b.report.viewNames[v];
        EXPECT_EQ(c.synthesised + c.sky + c.noSources + c.inconsistent, c.targets) << b.report.viewNames[v];
        all += c;
    }
    EXPECT_GT(all.targets, 0u);
    EXPECT_GT(all.synthesised, 0u);
    const std::string line = formatSynthesisCounts(b.report);
    std::cout << line << "\n";
    EXPECT_NE(line.find(fmt::format("{} of {} superpixels", all.targets, all.superpixels)), std::string::npos);
}
