#pragma once
// Where each chunk of a package lies in the web export: the package split into files that a
// static HTTP server serves whole, so that a browser fetches what the first frame needs and
// then one file per view, nearest view first. The export writes the files from this function
// and the web player reads them by it, so the two cannot disagree.
//
//   head.bin          bytes [0, end of the TOC) of the package, unchanged
//   index.bin         group 0: every scene-level chunk and every view's CAMERA and
//                     SUPERPIXELS chunks (view choice needs them before any view is loaded)
//   view-NNNNN.bin    group 1 + N: view N's other chunks (image, labels, meshes, ...)
//
// Each group file is its chunks' stored bytes concatenated in TOC order, without padding:
// every chunk keeps the bytes its content hash covers, so the reader verifies it unchanged.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tessera/format/ChunkLayouts.h"

namespace tessera::format {

inline constexpr uint32_t kWebIndexGroup = 0;

// The file (group) a chunk is in and the offset of its first byte in that file.
struct WebChunkPlace {
    uint32_t group = kWebIndexGroup;
    uint64_t offset = 0;
    bool operator==(const WebChunkPlace&) const = default;
};

// The group of one TOC entry: 0 for index.bin, 1 + view for view-<view>.bin.
uint32_t webGroupOf(const TocEntry& entry);

// One place per TOC entry, in TOC order (the entries of a validated package).
std::vector<WebChunkPlace> webChunkGroups(std::span<const TocEntry> toc);

// The size in bytes of each group file, 1 + viewCount of them (a view without chunks outside
// the index has an empty file).
std::vector<uint64_t> webGroupSizes(std::span<const TocEntry> toc, uint32_t viewCount);

// The bytes head.bin holds: the header and the TOC, everything before the first chunk.
uint64_t webHeadSize(const FileHeader& header);

// "index.bin" for group 0, "view-00012.bin" for group 13.
std::string webGroupFileName(uint32_t group);

}  // namespace tessera::format
