// The sparse reader (PackageReader::fromHead) and the web chunk groups: a package split into
// head, index and per-view files as the web export writes it, read back chunk group by chunk
// group, decodes exactly as the whole file does; bad heads and bad or missing chunks fail with
// a message that names the chunk.
#include <gtest/gtest.h>

#include <random>

#include "PackageTestUtil.h"
#include "tessera/core/Hash.h"
#include "tessera/format/WebChunkGroups.h"

using namespace tessera;
using namespace tessera::format;
using namespace tessera::format::testing;

namespace {

// The package split as export-web writes it: head.bin, then each group file.
struct WebSplit {
    std::vector<std::byte> head;
    std::vector<std::vector<std::byte>> groups;  // [0] index.bin, [1 + v] view-v.bin
};

WebSplit splitForWeb(const std::vector<std::byte>& bytes) {
    const FileHeader h = headerOf(bytes);
    std::vector<TocEntry> toc;
    for (size_t i = 0; i < h.chunkCount; ++i) toc.push_back(entryOf(bytes, i));
    WebSplit split;
    split.head.assign(bytes.begin(), bytes.begin() + std::ptrdiff_t(webHeadSize(h)));
    const auto sizes = webGroupSizes(toc, h.viewCount);
    split.groups.resize(sizes.size());
    for (size_t g = 0; g < sizes.size(); ++g) split.groups[g].resize(sizes[g]);
    const auto places = webChunkGroups(toc);
    for (size_t i = 0; i < toc.size(); ++i)
        std::copy_n(bytes.begin() + std::ptrdiff_t(toc[i].offset), toc[i].storedSize,
                    split.groups[places[i].group].begin() + std::ptrdiff_t(places[i].offset));
    return split;
}

PackageReader sparseReader(const WebSplit& split, uint64_t fileSize) {
    auto reader = PackageReader::fromHead(split.head, fileSize, "web.tpk");
    EXPECT_TRUE(reader.ok()) << reader.error().message;
    return std::move(reader).value();
}

template <class T>
void expectSame(const Result<T>& whole, const Result<T>& sparse, const char* what) {
    ASSERT_TRUE(whole.ok()) << what << ": " << whole.error().message;
    ASSERT_TRUE(sparse.ok()) << what << ": " << sparse.error().message;
    EXPECT_EQ(*whole, *sparse) << what;
}

void expectSameView(const PackageReader& whole, const PackageReader& sparse, uint32_t v) {
    expectSame(whole.camera(v), sparse.camera(v), "camera");
    expectSame(whole.colourImage(v), sparse.colourImage(v), "image");
    expectSame(whole.labelMap(v), sparse.labelMap(v), "label map");
    expectSame(whole.superpixels(v), sparse.superpixels(v), "superpixels");
    expectSame(whole.labels(v), sparse.labels(v), "labels");
    expectSame(whole.depthSamples(v), sparse.depthSamples(v), "depth samples");
    expectSame(whole.warpMeshes(v), sparse.warpMeshes(v), "warp meshes");
    expectSame(whole.likelihoodTerms(v), sparse.likelihoodTerms(v), "likelihood terms");
    expectSame(whole.depthMeshes(v), sparse.depthMeshes(v), "depth meshes");
}

std::string headError(std::vector<std::byte> head, std::optional<uint64_t> fileSize) {
    auto reader = PackageReader::fromHead(std::move(head), fileSize, "web.tpk");
    return reader.ok() ? std::string() : reader.error().message;
}

}  // namespace

TEST(WebChunkGroups, IndexHoldsSceneChunksCamerasAndSuperpixelsInTocOrder) {
    const auto bytes = sampleBytes();
    const FileHeader h = headerOf(bytes);
    std::vector<TocEntry> toc;
    for (size_t i = 0; i < h.chunkCount; ++i) toc.push_back(entryOf(bytes, i));
    const auto places = webChunkGroups(toc);
    ASSERT_EQ(places.size(), toc.size());
    std::vector<uint64_t> ends(h.viewCount + 1, 0);
    for (size_t i = 0; i < toc.size(); ++i) {
        const auto type = ChunkType(toc[i].type);
        const bool index = toc[i].view == kSceneLevel || type == ChunkType::Camera ||
                           type == ChunkType::Superpixels;
        const uint32_t group = index ? 0 : 1 + toc[i].view;
        EXPECT_EQ(places[i].group, group) << "chunk " << i;
        EXPECT_EQ(places[i].offset, ends[group]) << "chunks are concatenated without padding";
        ends[group] += toc[i].storedSize;
    }
    EXPECT_EQ(webGroupSizes(toc, h.viewCount), ends);
    EXPECT_EQ(webHeadSize(h), 64u + 64u * h.chunkCount);
    EXPECT_EQ(webGroupFileName(0), "index.bin");
    EXPECT_EQ(webGroupFileName(13), "view-00012.bin");
}

TEST(SparseReader, DecodesTheSameAsTheWholeFile) {
    const auto bytes = sampleBytes();
    auto whole = PackageReader::fromBytes(bytes, "whole.tpk");
    ASSERT_TRUE(whole.ok()) << whole.error().message;
    const WebSplit split = splitForWeb(bytes);
    PackageReader sparse = sparseReader(split, bytes.size());
    EXPECT_TRUE(sparse.sparse());
    EXPECT_EQ(sparse.viewCount(), whole->viewCount());
    EXPECT_EQ(sparse.entries().size(), whole->entries().size());
    for (uint32_t g = 0; g < split.groups.size(); ++g) {
        auto status = sparse.provideWebGroup(g, split.groups[g]);
        ASSERT_TRUE(status.ok()) << status.error().message;
    }
    expectSame(whole->metadata(), sparse.metadata(), "metadata");
    expectSame(whole->labelStatistics(), sparse.labelStatistics(), "statistics");
    for (uint32_t v = 0; v < kSampleViews; ++v) expectSameView(*whole, sparse, v);
}

TEST(SparseReader, ChunkNotLoadedNamesTheChunk) {
    const auto bytes = sampleBytes();
    const WebSplit split = splitForWeb(bytes);
    PackageReader reader = sparseReader(split, bytes.size());
    auto image = reader.colourImage(1);
    ASSERT_FALSE(image.ok());
    const size_t index = *reader.find(ChunkType::ColourImage, 1);
    EXPECT_EQ(image.error().message,
              fmt::format("web.tpk: chunk {} (COLOUR_IMAGE, view 1) not loaded", index));
    EXPECT_FALSE(reader.loaded(index));
    EXPECT_FALSE(reader.camera(0).ok()) << "the index is not loaded either";

    // The index alone: cameras and superpixels of every view, no view's image.
    ASSERT_TRUE(reader.provideWebGroup(0, split.groups[0]).ok());
    EXPECT_TRUE(reader.camera(1).ok());
    EXPECT_TRUE(reader.superpixels(1).ok());
    EXPECT_TRUE(reader.metadata().ok());
    EXPECT_FALSE(reader.colourImage(1).ok());

    ASSERT_TRUE(reader.provideWebGroup(2, split.groups[2]).ok());
    EXPECT_TRUE(reader.loaded(index));
    EXPECT_TRUE(reader.colourImage(1).ok());
    EXPECT_FALSE(reader.colourImage(0).ok()) << "view 0's group was not provided";

    reader.dropWebGroup(2);
    EXPECT_FALSE(reader.loaded(index));
    auto dropped = reader.warpMeshes(1);
    ASSERT_FALSE(dropped.ok());
    EXPECT_NE(dropped.error().message.find("(WARP_MESHES, view 1) not loaded"), std::string::npos)
        << dropped.error().message;
    EXPECT_TRUE(reader.camera(1).ok()) << "dropping a view keeps the index";

    // One chunk on its own.
    const TocEntry& e = reader.entries()[index];
    std::vector<std::byte> chunk(bytes.begin() + std::ptrdiff_t(e.offset),
                                 bytes.begin() + std::ptrdiff_t(e.offset + e.storedSize));
    ASSERT_TRUE(reader.provideChunk(index, chunk).ok());
    EXPECT_TRUE(reader.colourImage(1).ok());
    reader.dropChunk(index);
    EXPECT_FALSE(reader.colourImage(1).ok());
}

TEST(SparseReader, WrongSizeOrCorruptChunksAreRefusedWhole) {
    const auto bytes = sampleBytes();
    WebSplit split = splitForWeb(bytes);
    PackageReader reader = sparseReader(split, bytes.size());

    auto shortGroup = split.groups[1];
    shortGroup.pop_back();
    auto status = reader.provideWebGroup(1, shortGroup);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().message,
              fmt::format("web.tpk: view-00000.bin has {} bytes, the table of contents says {}",
                          shortGroup.size(), split.groups[1].size()));
    EXPECT_FALSE(reader.provideWebGroup(3, split.groups[1]).ok()) << "no group 3 with 2 views";

    // A flipped byte in the group's last chunk: no chunk of the group is provided.
    auto corrupt = split.groups[1];
    corrupt.back() ^= std::byte{0x01};
    status = reader.provideWebGroup(1, corrupt);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("content hash mismatch"), std::string::npos)
        << status.error().message;
    EXPECT_FALSE(reader.colourImage(0).ok());
    EXPECT_NE(reader.colourImage(0).error().message.find("not loaded"), std::string::npos);

    const size_t index = *reader.find(ChunkType::LabelMap, 0);
    const TocEntry& e = reader.entries()[index];
    std::vector<std::byte> chunk(bytes.begin() + std::ptrdiff_t(e.offset),
                                 bytes.begin() + std::ptrdiff_t(e.offset + e.storedSize));
    auto longer = chunk;
    longer.push_back(std::byte{0});
    status = reader.provideChunk(index, longer);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().message,
              fmt::format("web.tpk: chunk {} (LABEL_MAP, view 0): {} bytes provided, the table "
                          "of contents says {}",
                          index, longer.size(), chunk.size()));
    chunk[0] ^= std::byte{0x80};
    status = reader.provideChunk(index, chunk);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("content hash mismatch"), std::string::npos);
    EXPECT_FALSE(reader.provideChunk(reader.entries().size(), {}).ok());

    // A reader of the whole file takes no chunks.
    auto whole = PackageReader::fromBytes(bytes, "whole.tpk");
    ASSERT_TRUE(whole.ok());
    EXPECT_FALSE(whole->sparse());
    EXPECT_FALSE(whole->provideChunk(index, {}).ok());
}

TEST(SparseReader, HostileHeadsFailAsTheWholeFileDoes) {
    const auto bytes = sampleBytes();
    const WebSplit split = splitForWeb(bytes);
    const uint64_t size = bytes.size();

    EXPECT_NE(headError({split.head.begin(), split.head.begin() + 63}, size).find("too small"),
              std::string::npos);
    auto cut = split.head;
    cut.resize(cut.size() - 1);
    EXPECT_EQ(headError(cut, size),
              fmt::format("web.tpk: the {} bytes given end before the table of contents "
                          "(bytes 64..{})",
                          cut.size(), split.head.size() - 1));
    EXPECT_EQ(headError(split.head, size + 64),
              fmt::format("web.tpk: file is {} bytes but the header says {} (truncated or "
                          "appended)",
                          size + 64, size));
    auto longer = bytes;
    longer.resize(bytes.size() + 64);
    EXPECT_NE(headError(longer, std::nullopt).find("more than the"), std::string::npos);
    EXPECT_EQ(headError(split.head, std::nullopt), "") << "the file size is optional";

    auto badMagic = split.head;
    badMagic[1] = std::byte{'X'};
    EXPECT_NE(headError(badMagic, size).find("not a Tessera scene package"), std::string::npos);
    auto badToc = split.head;
    badToc[80] ^= std::byte{0x01};
    EXPECT_NE(headError(badToc, size).find("table of contents checksum"), std::string::npos);

    // A TOC entry pointing past the end, resealed: refused at once, with open()'s message.
    auto patched = bytes;
    TocEntry e = entryOf(patched, 2);
    e.offset = size;
    setEntry(patched, 2, e);
    reseal(patched);
    const std::vector<std::byte> patchedHead(patched.begin(),
                                             patched.begin() + std::ptrdiff_t(split.head.size()));
    auto opened = PackageReader::fromBytes(patched, "web.tpk");
    ASSERT_FALSE(opened.ok());
    EXPECT_EQ(headError(patchedHead, size), opened.error().message);
    EXPECT_NE(headError(patchedHead, size), "");
}

TEST(SparseReader, RandomHeadCorruptionFailsExactlyWhenOpenFails) {
    const auto bytes = sampleBytes();
    const size_t headSize = webHeadSize(headerOf(bytes));
    std::mt19937 random(7);
    for (int trial = 0; trial < 300; ++trial) {
        auto mutated = bytes;
        // Odd trials edit the TOC only and reseal it, to get past the checksums into the
        // entry checks; even ones flip any head byte.
        const bool toc = trial % 2 == 1;
        const int flips = 1 + int(random() % 3);
        for (int k = 0; k < flips; ++k) {
            const size_t at = toc ? 64 + random() % (headSize - 64) : random() % headSize;
            mutated[at] ^= std::byte(uint8_t(1u << (random() % 8)));
        }
        if (toc) reseal(mutated);
        const std::vector<std::byte> head(mutated.begin(),
                                          mutated.begin() + std::ptrdiff_t(headSize));
        const std::string sparse = headError(head, bytes.size());
        const std::string whole = openError(mutated);
        EXPECT_EQ(sparse.empty(), whole.empty()) << "sparse: " << sparse << "\nwhole: " << whole;
    }
}

// Every accessor of a view gives the same value or the same error from both readers.
template <class T>
void expectSameOutcome(const Result<T>& whole, const Result<T>& sparse, const std::string& what) {
    ASSERT_EQ(whole.ok(), sparse.ok()) << what << ": whole "
                                       << (whole.ok() ? std::string("ok") : whole.error().message)
                                       << ", sparse " << (sparse.ok() ? std::string("ok") : sparse.error().message);
    if (whole.ok()) {
        EXPECT_EQ(*whole, *sparse) << what;
    } else {
        // The same problem; the file name differs.
        const auto tail = [](const std::string& m) { return m.substr(std::min(m.find(':'), m.size())); };
        EXPECT_EQ(tail(whole.error().message), tail(sparse.error().message)) << what;
    }
}

TEST(SparseReader, CorruptChunksDecodeAsInTheWholeFile) {
    // Chunk bytes corrupted and their hashes resealed, so that the decoders' own checks run:
    // the split package fails (or not) exactly as the whole one does.
    const auto bytes = sampleBytes();
    std::mt19937 random(3);
    for (int trial = 0; trial < 200; ++trial) {
        auto mutated = bytes;
        const FileHeader h = headerOf(mutated);
        const size_t chunk = random() % h.chunkCount;
        TocEntry e = entryOf(mutated, chunk);
        if (e.storedSize == 0) continue;
        for (int k = 0; k < 1 + trial % 4; ++k)
            mutated[e.offset + random() % e.storedSize] ^= std::byte(uint8_t(1u << (random() % 8)));
        e.contentHash = hash64(std::span(mutated).subspan(e.offset, e.storedSize));
        setEntry(mutated, chunk, e);
        reseal(mutated);
        auto whole = PackageReader::fromBytes(mutated, "whole.tpk");
        ASSERT_TRUE(whole.ok()) << whole.error().message;
        const WebSplit split = splitForWeb(mutated);
        PackageReader sparse = sparseReader(split, mutated.size());
        for (uint32_t g = 0; g < split.groups.size(); ++g) ASSERT_TRUE(sparse.provideWebGroup(g, split.groups[g]).ok());
        const std::string what = fmt::format("trial {}, chunk {}", trial, chunk);
        expectSameOutcome(whole->metadata(), sparse.metadata(), what + " metadata");
        expectSameOutcome(whole->labelStatistics(), sparse.labelStatistics(), what + " statistics");
        for (uint32_t v = 0; v < kSampleViews; ++v) {
            expectSameOutcome(whole->camera(v), sparse.camera(v), what + " camera");
            expectSameOutcome(whole->colourImage(v), sparse.colourImage(v), what + " image");
            expectSameOutcome(whole->labelMap(v), sparse.labelMap(v), what + " label map");
            expectSameOutcome(whole->superpixels(v), sparse.superpixels(v), what + " superpixels");
            expectSameOutcome(whole->labels(v), sparse.labels(v), what + " labels");
            expectSameOutcome(whole->depthSamples(v), sparse.depthSamples(v), what + " samples");
            expectSameOutcome(whole->warpMeshes(v), sparse.warpMeshes(v), what + " meshes");
            expectSameOutcome(whole->likelihoodTerms(v), sparse.likelihoodTerms(v), what + " terms");
            expectSameOutcome(whole->depthMeshes(v), sparse.depthMeshes(v), what + " depth meshes");
        }
    }
}

TEST(SparseReader, AWholeFileGivenAsHeadHasEveryChunk) {
    const auto bytes = sampleBytes();
    auto whole = PackageReader::fromBytes(bytes, "whole.tpk");
    auto sparse = PackageReader::fromHead(bytes, bytes.size(), "web.tpk");
    ASSERT_TRUE(sparse.ok()) << sparse.error().message;
    for (size_t i = 0; i < sparse->entries().size(); ++i) EXPECT_TRUE(sparse->loaded(i));
    for (uint32_t v = 0; v < kSampleViews; ++v) expectSameView(*whole, *sparse, v);
}
