#include "tessera/editor/LabelSave.h"

#include <cstring>
#include <system_error>

#include "tessera/core/FileIO.h"
#include "tessera/core/Hash.h"

namespace tessera::editor {

using format::ChunkType;
using format::TocEntry;

format::LabelStatistics countLabels(const std::vector<std::vector<uint8_t>>& labels) {
    format::LabelStatistics stats;
    for (size_t v = 0; v < labels.size(); ++v) {
        format::ViewLabelCounts counts{static_cast<uint32_t>(v), {}};
        for (uint8_t label : labels[v])
            if (label < format::kLabelCount) ++counts.counts[label];
        stats.push_back(counts);
    }
    return stats;
}

namespace {

// Overwrites chunk `index`'s stored bytes (same size) and its TOC entry's hash.
Status overwriteChunk(std::vector<std::byte>& file, std::vector<TocEntry>& toc, size_t index,
                      std::span<const std::byte> bytes, const format::PackageReader& reader) {
    TocEntry& e = toc[index];
    if (e.codec != static_cast<uint32_t>(format::Codec::None))
        return makeError("{}: stored with a codec; only uncompressed chunks are rewritten", reader.describe(index));
    if (bytes.size() != e.storedSize)
        return makeError("{}: holds {} bytes, the edit has {}", reader.describe(index), e.storedSize, bytes.size());
    if (!bytes.empty()) std::memcpy(file.data() + e.offset, bytes.data(), bytes.size());
    e.contentHash = hash64(bytes);
    return {};
}

}  // namespace

Result<std::vector<std::byte>> packageWithLabels(const format::PackageReader& reader,
                                                 const std::vector<std::vector<uint8_t>>& labels) {
    if (labels.size() != reader.viewCount())
        return makeError("{}: {} views, the edit has labels for {}", reader.name(), reader.viewCount(), labels.size());
    // The original chunks, each hash-verified as it is read, at their original offsets
    // (the writer pads with zeros; the header and TOC are written below).
    std::vector<std::byte> file(reader.fileSize(), std::byte{0});
    for (size_t i = 0; i < reader.entries().size(); ++i) {
        TESSERA_TRY(const auto stored, reader.storedBytes(i));
        if (!stored.empty()) std::memcpy(file.data() + reader.entries()[i].offset, stored.data(), stored.size());
    }
    std::vector<TocEntry> toc = reader.entries();
    for (uint32_t v = 0; v < reader.viewCount(); ++v) {
        const auto index = reader.find(ChunkType::Labels, v);
        if (!index) return makeError("{}: view {} has no LABELS chunk", reader.name(), v);
        for (size_t s = 0; s < labels[v].size(); ++s)
            if (labels[v][s] >= format::kLabelCount)
                return makeError("view {}: superpixel {} has label {} (not 0..2)", v, s, labels[v][s]);
        TESSERA_CHECK(overwriteChunk(file, toc, *index, std::as_bytes(std::span(labels[v])), reader));
    }
    if (const auto index = reader.find(ChunkType::LabelStatistics, format::kSceneLevel)) {
        const format::LabelStatistics stats = countLabels(labels);
        TESSERA_CHECK(overwriteChunk(file, toc, *index, std::as_bytes(std::span(stats)), reader));
    }
    format::FileHeader header = reader.header();
    const auto tocBytes = std::as_bytes(std::span(toc));
    std::memcpy(file.data() + header.tocOffset, tocBytes.data(), tocBytes.size());
    header.tocHash = hash64(tocBytes);
    header.headerHash = 0;
    header.headerHash = hash64(std::as_bytes(std::span(&header, 1)));
    std::memcpy(file.data(), &header, sizeof(header));
    return file;
}

Status saveWithLabels(const format::PackageReader& reader, const std::filesystem::path& openPath,
                      const std::vector<std::vector<uint8_t>>& labels,
                      const std::filesystem::path& out, const SaveOptions& options) {
    std::error_code ec;
    if (!options.overwriteOpenFile && std::filesystem::equivalent(openPath, out, ec))
        return makeError("{}: is the open package; confirm to overwrite it", out.string());
    TESSERA_CHECK(checkOutputFile(out, "save"));
    TESSERA_TRY(auto bytes, packageWithLabels(reader, labels));
    // The new bytes must read back as a valid package with these labels before they land.
    TESSERA_TRY(const auto check, format::PackageReader::fromBytes(bytes, out.string()));
    for (uint32_t v = 0; v < check.viewCount(); ++v) {
        TESSERA_TRY(const auto stored, check.labels(v));
        if (stored != labels[v]) return makeError("{}: view {}: labels did not round-trip", out.string(), v);
    }
    TESSERA_TRY(auto file, AtomicFile::create(out));
    TESSERA_CHECK(file.write(bytes));
    return file.commit();
}

}  // namespace tessera::editor
