// The full package check: opening checks only the header and TOC, so a flipped byte inside a
// chunk or in the padding between chunks passes open(); verifyPackage() must catch every one.
#include <gtest/gtest.h>

#include "PackageTestUtil.h"
#include "tessera/format/PackageVerify.h"

using namespace tessera;
using namespace tessera::format;
using namespace tessera::format::testing;

TEST(PackageVerify, IntactPackageHasNoProblems) {
    auto reader = PackageReader::fromBytes(sampleBytes(), "sample.tpk");
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    int calls = 0;
    const VerifyReport report = verifyPackage(*reader, [&] { ++calls; });
    EXPECT_TRUE(report.ok()) << report.problems.front();
    EXPECT_EQ(report.chunksChecked, reader->entries().size());
    EXPECT_EQ(calls, int(reader->entries().size()));
    EXPECT_EQ(report.bytesChecked, reader->fileSize());
}

// Every byte of the file flipped in turn: either open() refuses it, or verify reports it.
TEST(PackageVerify, EverySingleByteFlipIsFound) {
    const std::vector<std::byte> original = sampleBytes();
    size_t refusedAtOpen = 0, foundByVerify = 0;
    for (size_t at = 0; at < original.size(); ++at) {
        std::vector<std::byte> bytes = original;
        bytes[at] ^= std::byte{0x20};
        auto reader = PackageReader::fromBytes(std::move(bytes), "flipped.tpk");
        if (!reader.ok()) {
            ++refusedAtOpen;
            continue;
        }
        const VerifyReport report = verifyPackage(*reader);
        ASSERT_FALSE(report.ok()) << "a flip at byte " << at << " of " << original.size()
                                  << " went unnoticed";
        EXPECT_NE(report.problems.front().find("flipped.tpk"), std::string::npos)
            << report.problems.front();
        ++foundByVerify;
    }
    // Most of the file is chunk content and padding, which only the full check reads.
    EXPECT_GT(foundByVerify, refusedAtOpen);
}

TEST(PackageVerify, ReportsEachCorruptChunkOnce) {
    std::vector<std::byte> bytes = sampleBytes();
    const size_t a = indexOf(bytes, ChunkType::DepthSamples);
    const size_t b = indexOf(bytes, ChunkType::Superpixels);
    for (size_t i : {a, b}) bytes[entryOf(bytes, i).offset] ^= std::byte{1};
    auto reader = PackageReader::fromBytes(std::move(bytes), "two.tpk");
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    const VerifyReport report = verifyPackage(*reader);
    ASSERT_EQ(report.problems.size(), 2u);
    for (const std::string& p : report.problems)
        EXPECT_NE(p.find("content hash mismatch"), std::string::npos) << p;
}
