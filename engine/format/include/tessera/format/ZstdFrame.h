#pragma once
// The two facts of a zstd frame the reader checks before decoding a chunk (the declared
// content size and the frame's length), read from the frame's header and block headers
// without decoding. The native reader asks libzstd (ZSTD_getFrameContentSize,
// ZSTD_findFrameCompressedSize); the web build, which decodes with a JavaScript library,
// reads them here (tests/format/ZstdFrameTest.cpp holds the two to the same answers).
// Safe for untrusted input: every read is bounds-checked.

#include <cstddef>
#include <cstdint>
#include <span>

namespace tessera::format {

struct ZstdFrame {
    bool valid = false;         // a standard zstd frame header, complete
    bool sizeDeclared = false;  // the header has a content size field
    uint64_t contentSize = 0;
    uint64_t frameSize = 0;     // the frame's bytes up to its checksum; 0: it runs past the end
};

// Whether `bytes` start with the magic number of a standard zstd frame (RFC 8878); legacy
// and skippable frames do not.
bool isStandardZstdFrame(std::span<const std::byte> bytes);

// Skippable frames and dictionary-free or not, any frame that is not a standard one is
// invalid here: a chunk holds one standard frame.
ZstdFrame parseZstdFrame(std::span<const std::byte> bytes);

}  // namespace tessera::format
