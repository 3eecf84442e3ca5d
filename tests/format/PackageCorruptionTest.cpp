// Rejection paths: truncation, byte flips, bad TOC entries, versions, hashes, unknown
// chunks, and content that fails the semantic checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "PackageTestUtil.h"

using namespace tessera;
using namespace tessera::format;
using namespace tessera::format::testing;

namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::vector<std::byte> withEntry(size_t index, void (*edit)(TocEntry&)) {
    auto bytes = sampleBytes();
    TocEntry e = entryOf(bytes, index);
    edit(e);
    setEntry(bytes, index, e);
    reseal(bytes);
    return bytes;
}

PackageReader readerFor(const PackageWriter& writer) {
    auto bytes = writer.serialize();
    EXPECT_TRUE(bytes.ok());
    auto reader = PackageReader::fromBytes(std::move(bytes).value(), "test.tpk");
    EXPECT_TRUE(reader.ok()) << reader.error().message;
    return std::move(reader).value();
}

}  // namespace

TEST(PackageCorruption, EveryTruncationFailsCleanly) {
    const auto bytes = sampleBytes();
    for (size_t length = 0; length < bytes.size(); ++length) {
        std::vector<std::byte> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(length));
        EXPECT_FALSE(openError(std::move(cut)).empty()) << "length " << length;
    }
}

TEST(PackageCorruption, HeaderAndTocByteFlipsAreRejected) {
    const auto bytes = sampleBytes();
    const FileHeader h = headerOf(bytes);
    const size_t end = h.tocOffset + h.chunkCount * sizeof(TocEntry);
    for (size_t i = 0; i < end; ++i) {
        auto flipped = bytes;
        flipped[i] ^= std::byte{0x01};
        EXPECT_FALSE(openError(std::move(flipped)).empty()) << "byte " << i;
    }
}

TEST(PackageCorruption, TextModeMangledIdentifier) {
    auto bytes = sampleBytes();
    bytes[4] = std::byte{'\n'};  // CR LF -> LF
    EXPECT_TRUE(contains(openError(bytes), "bad identifier"));
}

TEST(PackageCorruption, BadOffsetsAreRejected) {
    EXPECT_TRUE(contains(openError(withEntry(1, [](TocEntry& e) { e.offset += 1; })), "aligned"));
    EXPECT_TRUE(contains(openError(withEntry(1, [](TocEntry& e) { e.offset = 1ull << 62; })),
                         "outside the file"));
    EXPECT_TRUE(contains(openError(withEntry(1, [](TocEntry& e) { e.storedSize = ~0ull; })),
                         "outside the file"));
    EXPECT_TRUE(contains(openError(withEntry(0, [](TocEntry& e) { e.offset = 64; })), "overlaps"));
}

TEST(PackageCorruption, OverlappingChunksAreRejected) {
    auto bytes = sampleBytes();
    TocEntry e = entryOf(bytes, 2);
    e.offset = entryOf(bytes, 1).offset;
    setEntry(bytes, 2, e);
    reseal(bytes);
    const std::string error = openError(bytes);
    EXPECT_TRUE(contains(error, "overlaps")) << error;
    EXPECT_TRUE(contains(error, "chunk 2 (")) << error;
}

TEST(PackageCorruption, OversizedCountsAreRejected) {
    const auto sample = sampleBytes();
    const size_t superpixels = indexOf(sample, ChunkType::Superpixels);
    EXPECT_TRUE(contains(
        openError(withEntry(superpixels, [](TocEntry& e) { e.elementCount = 1ull << 60; })),
        "overflows"));
    EXPECT_TRUE(contains(openError(withEntry(superpixels, [](TocEntry& e) { ++e.elementCount; })),
                         "does not fit"));
    const size_t map = indexOf(sample, ChunkType::LabelMap);
    EXPECT_TRUE(contains(openError(withEntry(map, [](TocEntry& e) { e.rawSize = 1ull << 40; })),
                         "exceeds"));
    auto bytes = sample;
    FileHeader h = headerOf(bytes);
    h.viewCount = kMaxViews + 1;
    reseal(bytes, h);
    EXPECT_TRUE(contains(openError(bytes), "views exceed"));
    h = headerOf(sample);
    h.chunkCount = 1u << 30;  // only the header is resealed: the TOC would be huge
    h.headerHash = 0;
    h.headerHash = hash64(std::as_bytes(std::span(&h, 1)));
    bytes = sample;
    std::memcpy(bytes.data(), &h, sizeof(h));
    EXPECT_TRUE(contains(openError(bytes), "chunks exceed"));
}

TEST(PackageCorruption, ViewIndexAndCodecChecked) {
    const auto sample = sampleBytes();
    const size_t camera = indexOf(sample, ChunkType::Camera);
    EXPECT_TRUE(
        contains(openError(withEntry(camera, [](TocEntry& e) { e.view = 7; })), "view index 7"));
    EXPECT_TRUE(
        contains(openError(withEntry(camera, [](TocEntry& e) { e.codec = 42; })), "unknown codec"));
    EXPECT_TRUE(
        contains(openError(withEntry(camera, [](TocEntry& e) { e.codec = 1; })), "not valid"));
    EXPECT_TRUE(contains(openError(withEntry(0, [](TocEntry& e) { e.view = 0; })), "scene-level"));
}

TEST(PackageCorruption, WrongMajorRejectedMinorBumpAccepted) {
    auto bytes = sampleBytes();
    FileHeader h = headerOf(bytes);
    h.major = 2;
    reseal(bytes, h);
    EXPECT_TRUE(contains(openError(bytes), fmt::format("version 2.{} is not supported", kMinorVersion)));
    h.major = kMajorVersion;
    h.minor = kMinorVersion + 5;
    reseal(bytes, h);
    auto reader = PackageReader::fromBytes(bytes);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_TRUE(reader->superpixels(1).ok());
}

TEST(PackageCorruption, HashMismatchDetectedAtDecode) {
    auto bytes = sampleBytes();
    const size_t index = indexOf(bytes, ChunkType::Superpixels, 1, false);
    bytes[entryOf(bytes, index).offset + 5] ^= std::byte{0x40};
    auto reader = PackageReader::fromBytes(bytes, "flip.tpk");
    ASSERT_TRUE(reader.ok()) << "structure is intact; only content changed";
    EXPECT_TRUE(reader->superpixels(0).ok());  // other views unaffected
    auto result = reader->superpixels(1);
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(contains(result.error().message, "hash mismatch")) << result.error().message;
    EXPECT_TRUE(contains(result.error().message, "SUPERPIXELS, view 1"));
    EXPECT_TRUE(contains(result.error().message, "flip.tpk"));
}

TEST(PackageCorruption, UnknownRequiredRejectedUnknownOptionalSkipped) {
    for (bool required : {true, false}) {
        PackageWriter writer = sampleWriter();
        writer.addRawChunk(77, required ? kChunkRequired : 0, Codec::None, 0,
                           std::vector<std::byte>(10, std::byte{7}), 10);
        auto bytes = writer.serialize();
        ASSERT_TRUE(bytes.ok());
        auto reader = PackageReader::fromBytes(std::move(bytes).value());
        EXPECT_EQ(reader.ok(), !required);
        if (required) {
            EXPECT_TRUE(contains(reader.error().message, "unknown required chunk type 77"));
        } else {
            EXPECT_TRUE(reader->labels(0).ok());
            EXPECT_EQ(reader->entries().size(), headerOf(sampleBytes()).chunkCount + 1u);
        }
    }
}

TEST(PackageCorruption, DuplicateChunkRejected) {
    PackageWriter writer = sampleWriter();
    writer.addRawChunk(uint32_t(ChunkType::Labels), kChunkRequired, Codec::None, 1,
                       std::vector<std::byte>(4, std::byte{0}), 4, 4, 1);
    auto bytes = writer.serialize();
    ASSERT_TRUE(bytes.ok());
    EXPECT_TRUE(contains(openError(std::move(bytes).value()), "duplicate"));
}

TEST(PackageCorruption, SemanticChecks) {
    {
        PackageWriter writer;
        ViewContent view = sampleView(0);
        (*view.labels)[2] = 7;
        (*view.labelMap).ids[5] = 4;
        (*view.depthSamples)[0].depth = std::numeric_limits<float>::quiet_NaN();
        (*view.likelihoodTerms)[0].targetView = 9;
        writer.addView(view);
        const PackageReader reader = readerFor(writer);
        EXPECT_TRUE(contains(reader.labels(0).error().message, "label 7"));
        EXPECT_TRUE(contains(reader.labelMap(0).error().message, "superpixel id 4"));
        EXPECT_TRUE(contains(reader.depthSamples(0).error().message, "sample 0"));
        EXPECT_TRUE(contains(reader.likelihoodTerms(0).error().message, "target view 9"));
    }
    {
        PackageWriter writer;
        ViewContent view = sampleView(0);
        (*view.superpixels)[1].x1 = 40;
        view.camera.fx = std::numeric_limits<double>::infinity();
        writer.addView(view);
        const PackageReader reader = readerFor(writer);
        EXPECT_TRUE(contains(reader.camera(0).error().message, "non-finite"));
        EXPECT_FALSE(reader.superpixels(0).ok());
    }
    // Depth meshes: each hostile field is named.
    auto meshError = [](auto change) {
        PackageWriter writer;
        ViewContent view = sampleView(0);
        change(*view.depthMeshes);
        writer.addView(view);
        auto meshes = readerFor(writer).depthMeshes(0);
        return meshes.ok() ? std::string("no error") : meshes.error().message;
    };
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.depths[3] = -1.0f; }), "depth 3"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.depths[0] = std::numeric_limits<float>::infinity(); }), "depth 0"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.meshes[0].superpixel = 9; }), "superpixel id"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.meshes[0].cols = 0; }), "cells"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.meshes[0].rows = 100000; }), "cells"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.meshes[1].firstDepth = 4; m.meshes[1].cols = m.meshes[1].rows = 3; }),
                         "outside the chunk"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.meshes[0].x0 = -100; }), "outside the"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { m.cellSize = 0.0f; }), "cell size"));
    EXPECT_TRUE(contains(meshError([](DepthMeshes& m) { std::swap(m.meshes[0], m.meshes[1]); }), "sorted"));
    {
        PackageWriter writer;
        ViewContent view = sampleView(0);
        (*view.superpixels)[1].x1 = 40;
        (*view.warpMeshes).triangles[0][1] = 20;  // vertex of another superpixel
        (*view.warpMeshes).ranges[3].vertexCount = 99;
        writer.addView(view);
        const PackageReader reader = readerFor(writer);
        EXPECT_TRUE(contains(reader.superpixels(0).error().message, "bounding box"));
        EXPECT_TRUE(contains(reader.warpMeshes(0).error().message, "range 3"));
        (*view.warpMeshes).ranges[3].vertexCount = 9;
        PackageWriter second;
        second.addView(view);
        EXPECT_TRUE(contains(readerFor(second).warpMeshes(0).error().message, "outside its range"));
    }
}
