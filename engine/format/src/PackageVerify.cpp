#include "tessera/format/PackageVerify.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>

namespace tessera::format {
namespace {

// Decodes a known chunk through its typed accessor, so that its structure (counts, ranges,
// references between chunks) is checked as the runtime would check it.
Status decodeChunk(const PackageReader& reader, const TocEntry& e) {
    auto check = [](const auto& result) -> Status {
        if (!result.ok()) return result.error();
        return {};
    };
    switch (static_cast<ChunkType>(e.type)) {
        case ChunkType::Metadata: return check(reader.metadata());
        case ChunkType::Camera: return check(reader.camera(e.view));
        case ChunkType::ColourImage: return check(reader.colourImage(e.view));
        case ChunkType::LabelMap: return check(reader.labelMap(e.view));
        case ChunkType::Superpixels: return check(reader.superpixels(e.view));
        case ChunkType::Labels: return check(reader.labels(e.view));
        case ChunkType::DepthSamples: return check(reader.depthSamples(e.view));
        case ChunkType::WarpMeshes: return check(reader.warpMeshes(e.view));
        case ChunkType::LikelihoodTerms: return check(reader.likelihoodTerms(e.view));
        case ChunkType::LabelStatistics: return check(reader.labelStatistics());
        case ChunkType::DepthMeshes: return check(reader.depthMeshes(e.view));
    }
    return {};
}

// The first non-zero byte in [begin, end), if any.
std::optional<uint64_t> firstNonZero(std::span<const std::byte> bytes, uint64_t begin,
                                     uint64_t end) {
    for (uint64_t i = begin; i < end; ++i)
        if (bytes[i] != std::byte{0}) return i;
    return std::nullopt;
}

}  // namespace

VerifyReport verifyPackage(const PackageReader& reader, const std::function<void()>& onChunk) {
    const std::vector<TocEntry>& entries = reader.entries();
    std::vector<std::optional<std::string>> chunkProblems(entries.size());
    tbb::parallel_for(size_t{0}, entries.size(), [&](size_t i) {
        Status status;
        if (auto stored = reader.storedBytes(i); !stored.ok())
            status = stored.error();
        else if (isKnownChunkType(entries[i].type))
            status = decodeChunk(reader, entries[i]);
        if (!status.ok()) chunkProblems[i] = status.error().message;
        if (onChunk) onChunk();
    });

    VerifyReport report;
    report.chunksChecked = entries.size();
    for (auto& problem : chunkProblems)
        if (problem) report.problems.push_back(std::move(*problem));

    // Everything that is neither header, TOC nor a chunk is padding, written as zeros: a
    // flipped byte there is corruption too.
    struct Region {
        uint64_t begin, end;
    };
    std::vector<Region> used{{0, sizeof(FileHeader)}};
    const FileHeader& h = reader.header();
    used.push_back({h.tocOffset, h.tocOffset + uint64_t{h.chunkCount} * sizeof(TocEntry)});
    for (const TocEntry& e : entries) used.push_back({e.offset, e.offset + e.storedSize});
    std::sort(used.begin(), used.end(),
              [](const Region& a, const Region& b) { return a.begin < b.begin; });
    const std::span<const std::byte> bytes = reader.fileBytes();
    uint64_t cursor = 0;
    auto checkGap = [&](uint64_t end) {
        if (auto at = firstNonZero(bytes, cursor, end))
            report.problems.push_back(fmt::format(
                "{}: byte {} is not zero (padding between chunks, bytes {}..{})", reader.name(),
                *at, cursor, end - 1));
    };
    for (const Region& r : used) {
        if (r.begin > cursor) checkGap(std::min<uint64_t>(r.begin, bytes.size()));
        cursor = std::max(cursor, r.end);
    }
    if (cursor < bytes.size()) checkGap(bytes.size());
    report.bytesChecked = bytes.size();
    return report;
}

}  // namespace tessera::format
