// `tessera-bake densify` on a small synthetic capture, checked against its ground-truth
// depth: accuracy and completeness of the depth maps, the density and reprojection error of
// the fused points, and that the bake imports them. One process: the capture and its
// densification are made once.
#include <gtest/gtest.h>

#include <filesystem>
#include <utility>

#include "bake/Bake.h"
#include "densify/DenseCloudWriter.h"
#include "densify/Densify.h"
#include "import/CaptureImport.h"
#include "import/DensePoints.h"
#include "tessera/format/PackageReader.h"
#include "DensifyFixture.h"

namespace fs = std::filesystem;
using namespace tessera;

using test::densified;
using test::scratch;

TEST(Densify, DepthMapsMatchTheGroundTruth) {
    const auto& s = densified().summary;
    ASSERT_TRUE(s.filteredAccuracy);
    ASSERT_TRUE(s.rawAccuracy);
    // The consistency filter must remove errors, not only pixels.
    EXPECT_LT(s.filteredAccuracy->medianRelativeError, s.rawAccuracy->medianRelativeError);
    // Floors with a margin under what this capture gives (the summary prints it), over the
    // surface pixels, plaster and foliage included.
    EXPECT_LT(s.filteredAccuracy->medianRelativeError, 0.015);
    EXPECT_GT(s.filteredAccuracy->within1Percent, 0.4);
    EXPECT_GT(s.filteredAccuracy->completeness, 0.25);
}

TEST(Densify, FusedPointsAreDenseAndReprojectWithinAPixel) {
    const auto& s = densified().summary;
    EXPECT_EQ(s.views, 6u);
    // The synthetic capture's own points already imitate multi-view stereo (tens of
    // thousands per view), so density is checked per pixel here and against the real
    // captures' SfM points in the README: most surface pixels on the 2x2 fusion grid give a
    // point, i.e. observations >= 2 views x 1/4 of the pixels x completeness.
    const double pixels = 6.0 * 240 * 160;
    EXPECT_GT(static_cast<double>(s.denseObservations), 0.1 * pixels);
    EXPECT_LE(s.medianReprojectionError, 1.0);
    EXPECT_GT(s.medianReprojectionError, 0.0);  // fused from several views: not exact
}

TEST(Densify, TheCloudReadsBackAndTheBakeImportsIt) {
    const auto& d = densified();
    auto points = baker::readDensePoints(d.capture / "dense" / "points.ply");
    ASSERT_TRUE(points.ok()) << points.error().message;
    EXPECT_EQ(points->size(), d.summary.densePoints);
    for (const auto& p : *points) {
        ASSERT_GE(p.visibleIn.size(), 2u);  // the view and an agreeing neighbour
        for (uint32_t i : p.visibleIn) ASSERT_LT(i, 6u);
    }
    baker::ImportOptions sparseOnly;
    sparseOnly.useDense = false;
    auto without = baker::importCapture(d.capture, sparseOnly);
    auto with = baker::importCapture(d.capture, baker::ImportOptions{});
    ASSERT_TRUE(without.ok() && with.ok());
    size_t sparseObs = 0, denseObs = 0;
    for (const auto& v : without->views) sparseObs += v.observations.size();
    for (const auto& v : with->views) denseObs += v.observations.size();
    EXPECT_GT(denseObs, sparseObs + d.summary.denseObservations / 2);
}

TEST(Densify, HeldOutViewsAreLeftOutOfTheStereo) {
    const auto& d = densified();
    densify::DensifyOptions o;
    o.capture = d.capture;
    o.maxSize = 120;
    o.holdout = "every8";
    o.out = scratch("holdout") / "points.ply";
    auto r = densify::runDensify(o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->views, 5u);
    auto points = baker::readDensePoints(o.out);
    ASSERT_TRUE(points.ok()) << points.error().message;
    for (const auto& p : *points)
        for (uint32_t i : p.visibleIn) ASSERT_NE(i, 0u);  // the first image by id is held out
}

TEST(Densify, ReportsACaptureWithoutAModel) {
    const fs::path dir = scratch("empty");
    fs::create_directories(dir / "images");
    densify::DensifyOptions o;
    o.capture = dir;
    auto r = densify::runDensify(o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("sparse"), std::string::npos) << r.error().message;
}

// With densify's points the bake's default superpixel size comes down from 24 (these
// 240x160 photos are under the 8 px floor in proportion, so the samples it holds decide);
// without them it stays 24. The package records the size used.
TEST(Densify, TheBakeSizesSuperpixelsToTheDenseDepth) {
    const auto& d = densified();
    baker::BakeOptions options;  // --superpixel-size auto
    options.selection.neighbours = 2;
    const fs::path folder = scratch("densify-superpixel-size");
    auto dense = baker::bakeCapture(d.capture, folder / "dense.tpk", options);
    ASSERT_TRUE(dense.ok()) << dense.error().message;
    EXPECT_GE(dense->superpixelSize, 8) << dense->superpixelScale;
    EXPECT_LT(dense->superpixelSize, 24) << dense->superpixelScale;
    EXPECT_EQ(dense->superpixelScale.rfind(std::to_string(dense->superpixelSize) + " px (", 0), 0u)
        << dense->superpixelScale;

    options.import.useDense = false;
    auto sparse = baker::bakeCapture(d.capture, folder / "sparse.tpk", options);
    ASSERT_TRUE(sparse.ok()) << sparse.error().message;
    EXPECT_EQ(sparse->superpixelSize, 24) << sparse->superpixelScale;

    for (const auto& [file, size] : {std::pair{"dense.tpk", dense->superpixelSize}, std::pair{"sparse.tpk", 24}}) {
        auto reader = format::PackageReader::open(folder / file);
        ASSERT_TRUE(reader.ok()) << reader.error().message;
        auto meta = reader->metadata();
        ASSERT_TRUE(meta.ok()) << meta.error().message;
        EXPECT_EQ((*meta)["options"]["superpixels"]["region_size"], size) << file;
    }
}
