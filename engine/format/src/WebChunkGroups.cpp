#include "tessera/format/WebChunkGroups.h"

#include <fmt/format.h>

namespace tessera::format {

uint32_t webGroupOf(const TocEntry& entry) {
    if (entry.view == kSceneLevel) return kWebIndexGroup;
    const auto type = static_cast<ChunkType>(entry.type);
    if (type == ChunkType::Camera || type == ChunkType::Superpixels) return kWebIndexGroup;
    return 1 + entry.view;
}

std::vector<WebChunkPlace> webChunkGroups(std::span<const TocEntry> toc) {
    std::vector<WebChunkPlace> places(toc.size());
    std::vector<uint64_t> ends;  // running size of each group seen so far
    for (size_t i = 0; i < toc.size(); ++i) {
        const uint32_t group = webGroupOf(toc[i]);
        if (group >= ends.size()) ends.resize(size_t{group} + 1, 0);
        places[i] = {group, ends[group]};
        ends[group] += toc[i].storedSize;
    }
    return places;
}

std::vector<uint64_t> webGroupSizes(std::span<const TocEntry> toc, uint32_t viewCount) {
    std::vector<uint64_t> sizes(size_t{viewCount} + 1, 0);
    for (const TocEntry& entry : toc) {
        const uint32_t group = webGroupOf(entry);
        if (group < sizes.size()) sizes[group] += entry.storedSize;
    }
    return sizes;
}

uint64_t webHeadSize(const FileHeader& header) {
    return header.tocOffset + uint64_t{header.chunkCount} * sizeof(TocEntry);
}

std::string webGroupFileName(uint32_t group) {
    if (group == kWebIndexGroup) return "index.bin";
    return fmt::format("view-{:05d}.bin", group - 1);
}

}  // namespace tessera::format
