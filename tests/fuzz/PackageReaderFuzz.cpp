// libFuzzer target for the package reader: opens the input and decodes every chunk. Each
// input is tried twice: as it is (reaching the structural checks) and with its checksums
// recomputed (so mutations reach the chunk decoders past the hash checks).
#include <cstring>

#include "tessera/core/ByteReader.h"
#include "tessera/core/Hash.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/ViewExposure.h"

using namespace tessera;
using namespace tessera::format;

namespace {

void decodeEverything(std::vector<std::byte> bytes) {
    auto reader = PackageReader::fromBytes(std::move(bytes), "fuzz.tpk");
    if (!reader) return;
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
