// Round trip of every chunk type, determinism, reading from a file, concurrent decoding.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <thread>

#include "PackageTestUtil.h"

using namespace tessera;
using namespace tessera::format;
using namespace tessera::format::testing;

namespace {

void expectSameView(const PackageReader& reader, uint32_t v) {
    const ViewContent expected = sampleView(v);
    auto camera = reader.camera(v);
    ASSERT_TRUE(camera.ok()) << camera.error().message;
    EXPECT_EQ(*camera, expected.camera);
    auto image = reader.colourImage(v);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(*image, *expected.image);
    auto map = reader.labelMap(v);
    ASSERT_TRUE(map.ok()) << map.error().message;
    EXPECT_EQ(*map, *expected.labelMap);
    auto superpixels = reader.superpixels(v);
    ASSERT_TRUE(superpixels.ok()) << superpixels.error().message;
    EXPECT_EQ(*superpixels, *expected.superpixels);
    auto labels = reader.labels(v);
    ASSERT_TRUE(labels.ok()) << labels.error().message;
    EXPECT_EQ(*labels, *expected.labels);
    auto samples = reader.depthSamples(v);
    ASSERT_TRUE(samples.ok()) << samples.error().message;
    EXPECT_EQ(*samples, *expected.depthSamples);
    auto terms = reader.likelihoodTerms(v);
    ASSERT_TRUE(terms.ok()) << terms.error().message;
    EXPECT_EQ(*terms, *expected.likelihoodTerms);
    auto depth = reader.depthMeshes(v);
    ASSERT_TRUE(depth.ok()) << depth.error().message;
    ASSERT_TRUE(depth->has_value());
    EXPECT_EQ(**depth, *expected.depthMeshes);

    auto meshes = reader.warpMeshes(v);
    ASSERT_TRUE(meshes.ok()) << meshes.error().message;
    const WarpMeshes& want = *expected.warpMeshes;
    EXPECT_EQ(meshes->ranges, want.ranges);
    EXPECT_EQ(meshes->triangles, want.triangles);  // sequential encoding keeps the order
    ASSERT_EQ(meshes->vertices.size(), want.vertices.size());
    // Draco quantises over the largest extent of the bounding box.
    float lo = 1e30f, hi = -1e30f;
    for (const auto& p : want.vertices)
        for (float c : p) lo = std::min(lo, c), hi = std::max(hi, c);
    const float tolerance = (hi - lo) / float((1 << WriterOptions{}.dracoPositionBits) - 1);
    float worst = 0;
    for (size_t i = 0; i < want.vertices.size(); ++i)
        for (int k = 0; k < 2; ++k)
            worst = std::max(worst, std::abs(meshes->vertices[i][k] - want.vertices[i][k]));
    EXPECT_LE(worst, tolerance);
}

}  // namespace

TEST(PackageRoundTrip, EveryChunkType) {
    auto reader = PackageReader::fromBytes(sampleBytes(), "sample.tpk");
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->viewCount(), kSampleViews);
    EXPECT_EQ(reader->header().major, kMajorVersion);
    EXPECT_EQ(reader->header().minor, kMinorVersion);
    auto metadata = reader->metadata();
    ASSERT_TRUE(metadata.ok()) << metadata.error().message;
    EXPECT_EQ(*metadata, sampleMetadata());
    auto stats = reader->labelStatistics();
    ASSERT_TRUE(stats.ok()) << stats.error().message;
    EXPECT_EQ(*stats, sampleStatistics());
    for (uint32_t v = 0; v < kSampleViews; ++v) expectSameView(*reader, v);
}

TEST(PackageRoundTrip, LayoutIsAlignedSortedAndGroupedPerView) {
    auto reader = PackageReader::fromBytes(sampleBytes());
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    uint64_t end = 0;
    uint32_t lastView = 0;
    for (const TocEntry& e : reader->entries()) {
        EXPECT_EQ(e.offset % kChunkAlignment, 0u);
        EXPECT_GE(e.offset, end);
        end = e.offset + e.storedSize;
        if (e.view != kSceneLevel) {
            EXPECT_GE(e.view, lastView);
            lastView = e.view;
        }
    }
    EXPECT_EQ(reader->entries().front().type, uint32_t(ChunkType::Metadata));
}

TEST(PackageRoundTrip, SerializeIsDeterministic) {
    const auto a = sampleBytes();
    const auto b = sampleBytes();
    EXPECT_EQ(a, b);
}

TEST(PackageRoundTrip, WriteAtomicallyAndOpenMapped) {
    const std::filesystem::path dir = TESSERA_TEST_OUTPUT_DIR "/format";
    std::filesystem::create_directories(dir);
    const auto path = dir / "roundtrip.tpk";
    ASSERT_TRUE(sampleWriter().write(path).ok());
    for (const auto& item : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(item.path().string().find(".tmp"), std::string::npos) << item.path();
    auto reader = PackageReader::open(path);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->fileSize(), std::filesystem::file_size(path));
    expectSameView(*reader, 1);
}

TEST(PackageRoundTrip, ConcurrentDecodingOfViews) {
    PackageWriter writer;
    for (uint32_t v = 0; v < 8; ++v) writer.addView(sampleView(v));
    auto bytes = writer.serialize();
    ASSERT_TRUE(bytes.ok());
    auto reader = PackageReader::fromBytes(std::move(bytes).value());
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    std::vector<std::thread> threads;
    std::atomic<int> failures{0};
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&] {
            for (uint32_t v = 0; v < 8; ++v)
                if (!reader->warpMeshes(v).ok() || !reader->labelMap(v).ok() ||
                    !reader->superpixels(v).ok())
                    ++failures;
        });
    for (auto& thread : threads) thread.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(PackageRoundTrip, MissingChunksAndViewsAreErrors) {
    PackageWriter writer;
    ViewContent view;
    view.camera = sampleView(0).camera;
    writer.addView(view);
    auto bytes = writer.serialize();
    ASSERT_TRUE(bytes.ok());
    auto reader = PackageReader::fromBytes(std::move(bytes).value(), "bare.tpk");
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_TRUE(reader->camera(0).ok());
    EXPECT_NE(reader->labelMap(0).error().message.find("no LABEL_MAP"), std::string::npos);
    EXPECT_NE(reader->camera(1).error().message.find("view 1 does not exist"), std::string::npos);
    EXPECT_FALSE(reader->metadata().ok());
}

TEST(PackageRoundTrip, WriterRejectsInconsistentLabelMap) {
    PackageWriter writer;
    ViewContent view = sampleView(0);
    view.labelMap->ids.pop_back();
    writer.addView(view);
    EXPECT_FALSE(writer.serialize().ok());
}

// Metadata holding a string that is not UTF-8 (an image name from a COLMAP model can be any
// bytes) is an error of serialize(), never nlohmann's type_error thrown out of the writer
// (a case tests/fuzz/PackageRoundTripFuzz.cpp reaches).
TEST(PackageRoundTrip, WriterRejectsMetadataThatIsNotUtf8) {
    PackageWriter writer = sampleWriter();
    writer.setMetadata({{"test_cameras", {{{"name", "caf\xE9.jpg"}}}}});
    Result<std::vector<std::byte>> bytes = makeError("not run");
    EXPECT_NO_THROW(bytes = writer.serialize());
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find("metadata"), std::string::npos) << bytes.error().message;
}

// A warp triangle naming a vertex past the end is refused by the writer: Draco would
// truncate its index into a valid-looking one, and the package would read back with a
// different mesh (a case tests/fuzz/PackageRoundTripFuzz.cpp reaches).
TEST(PackageRoundTrip, WriterRejectsTriangleIndexPastTheVertices) {
    PackageWriter writer;
    ViewContent view = sampleView(0);
    view.warpMeshes->triangles[3][2] = 33619984;
    writer.addView(view);
    auto bytes = writer.serialize();
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find("triangle 3 index 33619984"), std::string::npos)
        << bytes.error().message;
}

// A non-finite warp vertex is refused by the writer: Draco's encoder would throw
// std::length_error through serialize() from inside the TBB loop, ending the program (a case
// tests/fuzz/PackageRoundTripFuzz.cpp reaches).
TEST(PackageRoundTrip, WriterRejectsNonFiniteWarpVertices) {
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
        PackageWriter writer;
        ViewContent view = sampleView(0);
        view.warpMeshes->vertices[5][1] = bad;
        writer.addView(view);
        Result<std::vector<std::byte>> bytes = makeError("not run");
        EXPECT_NO_THROW(bytes = writer.serialize());
        ASSERT_FALSE(bytes.ok());
        EXPECT_NE(bytes.error().message.find("vertex 5 is not finite"), std::string::npos)
            << bytes.error().message;
    }
}

TEST(PackageRoundTrip, LargeImageChunksArePageAligned) {
    PackageWriter writer;
    ViewContent view = sampleView(0);
    view.image->bytes.resize(70000, std::byte{0x5A});
    writer.addView(view);
    auto bytes = writer.serialize();
    ASSERT_TRUE(bytes.ok());
    auto reader = PackageReader::fromBytes(std::move(bytes).value());
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    const auto index = reader->find(ChunkType::ColourImage, 0);
    ASSERT_TRUE(index.has_value());
    EXPECT_EQ(reader->entries()[*index].offset % kLargeChunkAlignment, 0u);
    EXPECT_EQ(reader->colourImage(0)->bytes, view.image->bytes);
}
