#include "tessera/format/ZstdFrame.h"

namespace tessera::format {
namespace {

uint64_t readLittle(const uint8_t* p, int bytes) {
    uint64_t value = 0;
    for (int i = bytes - 1; i >= 0; --i) value = value << 8 | p[i];
    return value;
}

constexpr uint32_t kZstdMagic = 0xFD2FB528u;

}  // namespace

// The layout is RFC 8878 section 3.1.1: magic, frame header descriptor, window descriptor
// (unless single segment), dictionary id, content size; then blocks of a 3-byte header each
// (last flag, type, size; an RLE block stores one byte whatever its size says), then the
// optional 4-byte checksum.
bool isStandardZstdFrame(std::span<const std::byte> bytes) {
    return bytes.size() >= 4 &&
           readLittle(reinterpret_cast<const uint8_t*>(bytes.data()), 4) == kZstdMagic;
}

ZstdFrame parseZstdFrame(std::span<const std::byte> bytes) {
    ZstdFrame frame;
    const auto* p = reinterpret_cast<const uint8_t*>(bytes.data());
    const uint64_t n = bytes.size();
    if (n < 5 || !isStandardZstdFrame(bytes)) return frame;
    const uint8_t descriptor = p[4];
    if (descriptor & 0x08) return frame;  // the reserved bit
    const int sizeFlag = descriptor >> 6;
    const bool singleSegment = (descriptor >> 5) & 1;
    const bool checksum = (descriptor >> 2) & 1;
    const int dictionaryFlag = descriptor & 3;
    const int sizeBytes[4] = {singleSegment ? 1 : 0, 2, 4, 8};
    const int dictionaryBytes[4] = {0, 1, 2, 4};
    uint64_t at = 5 + (singleSegment ? 0 : 1) + uint64_t(dictionaryBytes[dictionaryFlag]);
    const int fieldBytes = sizeBytes[sizeFlag];
    if (at + uint64_t(fieldBytes) > n) return frame;
    frame.valid = true;
    frame.sizeDeclared = fieldBytes > 0;
    frame.contentSize = readLittle(p + at, fieldBytes) + (fieldBytes == 2 ? 256 : 0);
    at += uint64_t(fieldBytes);
    for (;;) {
        if (at + 3 > n) return frame;
        const uint64_t header = readLittle(p + at, 3);
        at += 3;
        const uint64_t type = (header >> 1) & 3;
        if (type == 3) return frame;  // the reserved block type
        at += type == 1 ? 1 : header >> 3;
        if (at > n) return frame;
        if (header & 1) break;  // the last block
    }
    if (checksum) at += 4;
    if (at <= n) frame.frameSize = at;
    return frame;
}

}  // namespace tessera::format
