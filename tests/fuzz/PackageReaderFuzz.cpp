// libFuzzer target for the package reader: opens the input and decodes every chunk. Each
// input is tried twice: as it is (reaching the structural checks) and with its checksums
// recomputed (so mutations reach the chunk decoders past the hash checks). Each time the
// package is also read as the web player reads it, split into its web groups by a sparse
// reader (format/WebChunkGroups.h), which must agree with the whole-file reader, and every
// zstd chunk's frame is read by the web build's parseZstdFrame, which must agree with libzstd.
#include <zstd.h>

#include <cstdlib>
#include <cstring>

#include "tessera/core/ByteReader.h"
#include "tessera/core/Hash.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/ViewExposure.h"
#include "tessera/format/WebChunkGroups.h"
#include "tessera/format/ZstdFrame.h"

using namespace tessera;
using namespace tessera::format;

namespace {

// Aborts (a fuzzer finding) where the two readers disagree on whether a decode succeeds.
template <class T>
void agree(const Result<T>& whole, const Result<T>& sparse) {
    if (whole.ok() != sparse.ok() || (whole.ok() && !(*whole == *sparse))) std::abort();
}

void readSparse(const PackageReader& whole) {
    const auto bytes = whole.fileBytes();
    const auto& toc = whole.entries();
    const auto head = bytes.subspan(0, webHeadSize(whole.header()));
    auto sparse = PackageReader::fromHead({head.begin(), head.end()}, bytes.size(), "fuzz.tpk");
    if (!sparse) std::abort();
    const auto places = webChunkGroups(toc);
    const auto sizes = webGroupSizes(toc, whole.viewCount());
    std::vector<std::vector<std::byte>> groups(sizes.size());
    for (size_t g = 0; g < sizes.size(); ++g) groups[g].resize(sizes[g]);
    for (size_t i = 0; i < toc.size(); ++i)
        std::memcpy(groups[places[i].group].data() + places[i].offset, bytes.data() + toc[i].offset,
                    toc[i].storedSize);
    // A group with a chunk that fails its hash is refused whole: then its chunks one by one, so
    // that each fails or decodes as in the whole file.
    for (size_t g = 0; g < groups.size(); ++g) {
        if (sparse->provideWebGroup(uint32_t(g), groups[g])) continue;
        for (size_t i = 0; i < toc.size(); ++i)
            if (places[i].group == g) {
                const auto chunk = std::span(groups[g]).subspan(places[i].offset, toc[i].storedSize);
                (void)sparse->provideChunk(i, {chunk.begin(), chunk.end()});
            }
    }
    agree(whole.metadata(), sparse->metadata());
    agree(whole.labelStatistics(), sparse->labelStatistics());
    for (uint32_t v = 0; v < whole.viewCount(); ++v) {
        agree(whole.camera(v), sparse->camera(v));
        agree(whole.colourImage(v), sparse->colourImage(v));
        agree(whole.labelMap(v), sparse->labelMap(v));
        agree(whole.superpixels(v), sparse->superpixels(v));
        agree(whole.labels(v), sparse->labels(v));
        agree(whole.depthSamples(v), sparse->depthSamples(v));
        agree(whole.warpMeshes(v), sparse->warpMeshes(v));
        agree(whole.likelihoodTerms(v), sparse->likelihoodTerms(v));
        agree(whole.depthMeshes(v), sparse->depthMeshes(v));
    }
}

// parseZstdFrame against libzstd wherever libzstd gives an answer.
void checkZstdFrames(const PackageReader& reader) {
    const auto bytes = reader.fileBytes();
    for (const TocEntry& e : reader.entries()) {
        if (e.codec != uint32_t(Codec::Zstd)) continue;
        const auto stored = bytes.subspan(e.offset, e.storedSize);
        // Both readers refuse a chunk that is not one standard frame before they ask
        // libzstd, which also answers for its legacy formats.
        if (!isStandardZstdFrame(stored)) continue;
        const ZstdFrame frame = parseZstdFrame(stored);
        const unsigned long long declared = ZSTD_getFrameContentSize(stored.data(), stored.size());
        if (declared != ZSTD_CONTENTSIZE_ERROR && declared != ZSTD_CONTENTSIZE_UNKNOWN &&
            (!frame.valid || !frame.sizeDeclared || frame.contentSize != declared))
            std::abort();
        const size_t length = ZSTD_findFrameCompressedSize(stored.data(), stored.size());
        if (!ZSTD_isError(length) && (!frame.valid || frame.frameSize != length)) std::abort();
    }
}

void decodeEverything(std::vector<std::byte> bytes) {
    auto reader = PackageReader::fromBytes(std::move(bytes), "fuzz.tpk");
    if (!reader) return;
    readSparse(*reader);
    checkZstdFrames(*reader);
    if (auto meta = reader->metadata()) (void)viewExposures(*meta, reader->viewCount(), "fuzz.tpk");
    (void)reader->labelStatistics();
    for (uint32_t v = 0; v < reader->viewCount(); ++v) {
        (void)reader->camera(v);
        (void)reader->colourImage(v);
        (void)reader->labelMap(v);
        (void)reader->superpixels(v);
        (void)reader->labels(v);
        (void)reader->depthSamples(v);
        (void)reader->warpMeshes(v);
        (void)reader->likelihoodTerms(v);
    }
    for (size_t i = 0; i < reader->entries().size(); ++i) (void)reader->rawBytes(i);
}

// Recomputes content, TOC and header hashes where the structure allows it.
void reseal(std::vector<std::byte>& bytes) {
    if (bytes.size() < sizeof(FileHeader)) return;
    FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof(h));
    h.fileSize = bytes.size();
    const uint64_t tocSize = uint64_t{h.chunkCount} * sizeof(TocEntry);
    if (h.chunkCount <= kMaxChunks && rangeInside(h.tocOffset, tocSize, bytes.size())) {
        for (uint32_t i = 0; i < h.chunkCount; ++i) {
            TocEntry e;
            std::byte* at = bytes.data() + h.tocOffset + uint64_t{i} * sizeof(TocEntry);
            std::memcpy(&e, at, sizeof(e));
            if (rangeInside(e.offset, e.storedSize, bytes.size()))
                e.contentHash = hash64(std::span(bytes).subspan(e.offset, e.storedSize));
            std::memcpy(at, &e, sizeof(e));
        }
        h.tocHash = hash64(std::span(bytes).subspan(h.tocOffset, tocSize));
    }
    h.headerHash = 0;
    h.headerHash = hash64(std::as_bytes(std::span(&h, 1)));
    std::memcpy(bytes.data(), &h, sizeof(h));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto* begin = reinterpret_cast<const std::byte*>(data);
    std::vector<std::byte> bytes(begin, begin + size);
    decodeEverything(bytes);
    reseal(bytes);
    decodeEverything(std::move(bytes));
    return 0;
}
