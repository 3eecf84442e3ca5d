// PackageStream writes, chunk by chunk, the bytes PackageWriter::serialize() writes.
#include <gtest/gtest.h>

#include <filesystem>

#include "SamplePackage.h"
#include "tessera/core/FileIO.h"
#include "tessera/format/PackageStream.h"

namespace fs = std::filesystem;
using namespace tessera;
using namespace tessera::format;
using namespace tessera::format::testing;

namespace {

fs::path outputDir() {
    auto dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "format-stream";
    fs::create_directories(dir);
    return dir;
}

// The sample package's chunks in file order, encoded as the writer encodes them.
std::vector<EncodedChunk> sampleChunks(bool bigImage) {
    std::vector<EncodedChunk> chunks;
    chunks.push_back(*encodeMetadataChunk(sampleMetadata()));
    for (uint32_t v = 0; v < kSampleViews; ++v) {
        ViewContent view = sampleView(v);
        // A 70 KB image takes the 4096-byte alignment of large chunks.
        if (bigImage && v == 1) view.image->bytes.resize(70000, std::byte{0x5A});
        auto own = encodeViewChunks(view, v);
        EXPECT_TRUE(own.ok());
        for (auto& c : *own) chunks.push_back(std::move(c));
    }
    chunks.push_back(encodeLabelStatisticsChunk(sampleStatistics()));
    return chunks;
}

}  // namespace

TEST(PackageStream, WritesTheBytesOfSerialize) {
    for (bool big : {false, true}) {
        PackageWriter writer;
        writer.setMetadata(sampleMetadata());
        for (uint32_t v = 0; v < kSampleViews; ++v) {
            ViewContent view = sampleView(v);
            if (big && v == 1) view.image->bytes.resize(70000, std::byte{0x5A});
            writer.addView(std::move(view));
        }
        writer.setLabelStatistics(sampleStatistics());
        auto expected = writer.serialize();
        ASSERT_TRUE(expected.ok());

        const auto chunks = sampleChunks(big);
        const fs::path path = outputDir() / (big ? "big.tpk" : "small.tpk");
        auto stream = PackageStream::create(path, static_cast<uint32_t>(chunks.size()), kSampleViews);
        ASSERT_TRUE(stream.ok()) << stream.error().message;
        for (const auto& c : chunks) ASSERT_TRUE(stream->append(c).ok());
        auto size = stream->finish();
        ASSERT_TRUE(size.ok()) << size.error().message;
        auto written = readFile(path);
        ASSERT_TRUE(written.ok());
        EXPECT_EQ(*size, expected->size());
        EXPECT_TRUE(*written == *expected) << (big ? "with a large image" : "small");
    }
}

TEST(PackageStream, AWrongChunkCountWritesNothing) {
    const auto chunks = sampleChunks(false);
    const fs::path path = outputDir() / "short.tpk";
    fs::remove(path);
    {
        auto stream = PackageStream::create(path, static_cast<uint32_t>(chunks.size()) + 1, kSampleViews);
        ASSERT_TRUE(stream.ok());
        for (const auto& c : chunks) ASSERT_TRUE(stream->append(c).ok());
        auto size = stream->finish();
        ASSERT_FALSE(size.ok());
        EXPECT_NE(size.error().message.find("announced"), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(path));
    {
        auto stream = PackageStream::create(path, 1, kSampleViews);
        ASSERT_TRUE(stream.ok());
        ASSERT_TRUE(stream->append(chunks[0]).ok());
        EXPECT_FALSE(stream->append(chunks[1]).ok());
    }
    EXPECT_FALSE(fs::exists(path));
}
