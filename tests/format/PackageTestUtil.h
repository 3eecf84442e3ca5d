#pragma once
// Helpers for the format tests: patching a serialized package's header and TOC and
// re-sealing its checksums, so a test reaches the check it means to exercise.

#include <gtest/gtest.h>

#include <cstring>

#include "SamplePackage.h"
#include "tessera/core/Hash.h"
#include "tessera/format/PackageReader.h"

namespace tessera::format::testing {

inline std::vector<std::byte> sampleBytes() {
    auto bytes = sampleWriter().serialize();
    EXPECT_TRUE(bytes.ok());
    return std::move(bytes).value();
}

inline FileHeader headerOf(const std::vector<std::byte>& bytes) {
    FileHeader h;
    std::memcpy(&h, bytes.data(), sizeof(h));
    return h;
}

inline TocEntry entryOf(const std::vector<std::byte>& bytes, size_t i) {
    TocEntry e;
    std::memcpy(&e, bytes.data() + headerOf(bytes).tocOffset + i * sizeof(TocEntry), sizeof(e));
    return e;
}

inline void setEntry(std::vector<std::byte>& bytes, size_t i, const TocEntry& e) {
    std::memcpy(bytes.data() + headerOf(bytes).tocOffset + i * sizeof(TocEntry), &e, sizeof(e));
}

// Recomputes the TOC hash and the header hash after an edit.
inline void reseal(std::vector<std::byte>& bytes, FileHeader h) {
    h.tocHash = hash64(std::span(bytes).subspan(h.tocOffset, h.chunkCount * sizeof(TocEntry)));
    h.headerHash = 0;
    h.headerHash = hash64(std::as_bytes(std::span(&h, 1)));
    std::memcpy(bytes.data(), &h, sizeof(h));
}
inline void reseal(std::vector<std::byte>& bytes) {
    reseal(bytes, headerOf(bytes));
}

// Index of the first entry of `type` (for view, if given).
inline size_t indexOf(const std::vector<std::byte>& bytes, ChunkType type,
                      uint32_t view = kSceneLevel, bool anyView = true) {
    const FileHeader h = headerOf(bytes);
    for (size_t i = 0; i < h.chunkCount; ++i) {
        const TocEntry e = entryOf(bytes, i);
        if (e.type == uint32_t(type) && (anyView || e.view == view)) return i;
    }
    ADD_FAILURE() << "no chunk of type " << uint32_t(type);
    return 0;
}

inline std::string openError(std::vector<std::byte> bytes) {
    auto reader = PackageReader::fromBytes(std::move(bytes), "test.tpk");
    return reader.ok() ? std::string() : reader.error().message;
}

}  // namespace tessera::format::testing
