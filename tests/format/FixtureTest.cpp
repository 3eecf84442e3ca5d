// The committed fixtures of every format version must keep reading, with the content they
// were made from. Write a new one only for a new format version (see MakeFixture.cpp).
#include <gtest/gtest.h>

#include "SamplePackage.h"
#include "tessera/format/PackageReader.h"

using namespace tessera::format;
using namespace tessera::format::testing;

TEST(PackageFixture, Version1_0StillReads) {
    auto reader = PackageReader::open(TESSERA_SOURCE_DIR "/tests/format/fixtures/v1_0.tpk");
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->header().major, 1);
    EXPECT_EQ(reader->header().minor, 0);
    ASSERT_EQ(reader->viewCount(), kSampleViews);
    EXPECT_EQ(*reader->metadata(), sampleMetadata());
    LabelStatistics stats10;
    for (uint32_t v = 0; v < kSampleViews; ++v) stats10.push_back({v, {2, 1, 1, 0}});
    EXPECT_EQ(*reader->labelStatistics(), stats10);
    for (uint32_t v = 0; v < kSampleViews; ++v) {
        const ViewContent expected = sampleView10(v);
        auto camera = reader->camera(v);
        ASSERT_TRUE(camera.ok()) << camera.error().message;
        EXPECT_EQ(*camera, expected.camera);
        EXPECT_EQ(*reader->labelMap(v), *expected.labelMap);
        EXPECT_EQ(*reader->superpixels(v), *expected.superpixels);
        EXPECT_EQ(*reader->labels(v), *expected.labels);
        EXPECT_EQ(*reader->depthSamples(v), *expected.depthSamples);
        EXPECT_EQ(*reader->likelihoodTerms(v), *expected.likelihoodTerms);
        auto meshes = reader->warpMeshes(v);
        ASSERT_TRUE(meshes.ok()) << meshes.error().message;
        EXPECT_EQ(meshes->triangles, expected.warpMeshes->triangles);
        auto depth = reader->depthMeshes(v);
        ASSERT_TRUE(depth.ok()) << depth.error().message;
        EXPECT_FALSE(depth->has_value());
    }
}

namespace {

// A fixture of minor version 1 or later (the depth meshes exist from 1.1 on) holds the
// content `expected` gives per view.
void expectFixtureReads(const char* path, uint16_t minor, ViewContent (*expected)(uint32_t)) {
    auto reader = PackageReader::open(path);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->header().major, 1);
    EXPECT_EQ(reader->header().minor, minor);
    ASSERT_EQ(reader->viewCount(), kSampleViews);
    EXPECT_EQ(*reader->labelStatistics(), sampleStatistics());
    for (uint32_t v = 0; v < kSampleViews; ++v) {
        const ViewContent view = expected(v);
        EXPECT_EQ(*reader->superpixels(v), *view.superpixels) << path << " view " << v;
        EXPECT_EQ(*reader->labels(v), *view.labels) << path << " view " << v;
        EXPECT_EQ(*reader->likelihoodTerms(v), *view.likelihoodTerms) << path << " view " << v;
        auto depth = reader->depthMeshes(v);
        ASSERT_TRUE(depth.ok()) << depth.error().message;
        ASSERT_TRUE(depth->has_value()) << path << " view " << v;
        EXPECT_EQ(**depth, *view.depthMeshes) << path << " view " << v;
    }
}

}  // namespace

// 1.1 has no photo-consistency: its SUPERPIXELS word reads as "not evaluated".
TEST(PackageFixture, Version1_1StillReads) {
    expectFixtureReads(TESSERA_SOURCE_DIR "/tests/format/fixtures/v1_1.tpk", 1, sampleView11);
}

TEST(PackageFixture, Version1_2StillReads) {
    expectFixtureReads(TESSERA_SOURCE_DIR "/tests/format/fixtures/v1_2.tpk", 2, sampleView);
}
