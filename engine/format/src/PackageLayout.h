#pragma once
// The layout rules both writers follow (PackageWriter in memory, PackageStream on disk), in
// one place so that they lay out the same chunks in the same bytes.

#include <cstdint>
#include <span>

#include "tessera/core/Hash.h"
#include "tessera/format/ChunkLayouts.h"

namespace tessera::format::detail {

// Where a chunk may start: 4096-byte boundaries for large images and label maps (uploaded
// as they are), 64 bytes for everything else.
inline uint64_t alignmentFor(const TocEntry& entry) {
    const auto type = static_cast<ChunkType>(entry.type);
    const bool image = type == ChunkType::ColourImage || type == ChunkType::LabelMap;
    return image && entry.storedSize >= kLargeChunkThreshold ? kLargeChunkAlignment
                                                             : kChunkAlignment;
}

inline uint64_t alignUp(uint64_t offset, uint64_t alignment) {
    return (offset + alignment - 1) / alignment * alignment;
}

// The header of a file of `fileSize` bytes whose TOC (at offset 64) is `tocBytes`.
inline FileHeader makeHeader(uint64_t fileSize, uint32_t chunkCount, uint32_t viewCount,
                             std::span<const std::byte> tocBytes) {
    FileHeader header{};
    header.magic = kMagic;
    header.major = kMajorVersion;
    header.minor = kMinorVersion;
    header.fileSize = fileSize;
    header.tocOffset = sizeof(FileHeader);
    header.chunkCount = chunkCount;
    header.viewCount = viewCount;
    header.tocHash = hash64(tocBytes);
    header.headerHash = 0;
    header.headerHash = hash64(std::as_bytes(std::span(&header, 1)));
    return header;
}

}  // namespace tessera::format::detail
