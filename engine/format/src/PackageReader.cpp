// PackageReader: opening and structural validation (header, TOC), hash-verified access to
// a chunk's bytes. The typed decoders live in ChunkDecoders.cpp.
#include "tessera/format/PackageReader.h"

#include <cstring>

#include "ChunkCodecs.h"
#include "tessera/core/ByteReader.h"
#include "tessera/core/Hash.h"

namespace tessera::format {
namespace {

uint64_t indexKey(uint32_t type, uint32_t view) {
    return uint64_t{type} << 32 | view;
}

Codec expectedCodec(ChunkType type, uint32_t actual) {
    switch (type) {
        case ChunkType::Metadata:
            return Codec::Json;
        case ChunkType::ColourImage:
            return actual == static_cast<uint32_t>(Codec::Png) ? Codec::Png : Codec::Jpeg;
        case ChunkType::LabelMap:
        case ChunkType::DepthSamples:
        case ChunkType::LikelihoodTerms:
        case ChunkType::DepthMeshes:
            return Codec::Zstd;
        case ChunkType::WarpMeshes:
            return Codec::Draco;
        default:
            return Codec::None;
    }
}

// Stride and minimum raw size each known type must declare; 0 stride = not checked.
struct Shape {
    uint32_t stride;
    uint64_t headerBytes;  // bytes before the records in the raw content
    bool exact;            // raw == headerBytes + count * stride
    uint32_t stride10 = 0; // the record size of a 1.0 package, where it differs
};

Shape shapeOf(ChunkType type) {
    switch (type) {
        case ChunkType::Camera:
            return {sizeof(CameraHeader), 0, false};
        case ChunkType::ColourImage:
            return {0, sizeof(ImageHeader) + 1, false};
        case ChunkType::LabelMap:
            return {sizeof(uint32_t), sizeof(ImageHeader), true};
        case ChunkType::Superpixels:
            return {sizeof(SuperpixelRecord), 0, true, kSuperpixelRecordSize10};
        case ChunkType::Labels:
            return {1, 0, true};
        case ChunkType::DepthSamples:
            return {sizeof(DepthSample), 0, true};
        case ChunkType::WarpMeshes:
            return {sizeof(WarpMeshRange), sizeof(WarpMeshHeader), false};
        case ChunkType::LikelihoodTerms:
            return {sizeof(LikelihoodTerm), 0, true, kLikelihoodTermSize10};
        case ChunkType::LabelStatistics:
            return {sizeof(ViewLabelCounts), 0, true, kViewLabelCountsSize10};
        case ChunkType::DepthMeshes:
            return {sizeof(DepthMeshRecord), sizeof(DepthMeshHeader), false};
        case ChunkType::Metadata:
            return {0, 0, false};
    }
    return {0, 0, false};
}

}  // namespace

Result<PackageReader> PackageReader::open(const std::filesystem::path& path) {
    TESSERA_TRY(auto file, MappedFile::open(path));
    PackageReader reader;
    reader.m_name = path.string();
    reader.m_bytes = file.bytes();
    reader.m_file.emplace(std::move(file));
    const uint64_t size = reader.m_bytes.size();
    return validate(std::move(reader), size);
}

Result<PackageReader> PackageReader::fromBytes(std::vector<std::byte> bytes, std::string name) {
    PackageReader reader;
    reader.m_name = std::move(name);
    reader.m_owned = std::move(bytes);
    reader.m_bytes = reader.m_owned;  // vector moves keep their buffer, so this stays valid
    const uint64_t size = reader.m_bytes.size();
    return validate(std::move(reader), size);
}

Result<PackageReader> PackageReader::fromHead(std::vector<std::byte> head,
                                              std::optional<uint64_t> fileSize, std::string name) {
    PackageReader reader;
    reader.m_name = std::move(name);
    reader.m_sparse = true;
    // Shared so that chunks lying inside the head can point into it as into a web group.
    reader.m_head = std::make_shared<const std::vector<std::byte>>(std::move(head));
    reader.m_bytes = *reader.m_head;
    TESSERA_TRY(PackageReader out, validate(std::move(reader), fileSize));
    out.m_provided.resize(out.m_entries.size());
    for (size_t i = 0; i < out.m_entries.size(); ++i) {
        const TocEntry& e = out.m_entries[i];
        if (e.offset + e.storedSize <= out.m_head->size()) out.m_provided[i] = {out.m_head, e.offset};
    }
    out.m_webPlaces = webChunkGroups(out.m_entries);
    out.m_webGroupSizes = webGroupSizes(out.m_entries, out.viewCount());
    return out;
}

Result<PackageReader> PackageReader::validate(PackageReader reader,
                                              std::optional<uint64_t> declaredSize) {
    const std::string& name = reader.m_name;
    const std::span<const std::byte> bytes = reader.m_bytes;
    if (bytes.size() < sizeof(FileHeader))
        return makeError("{}: too small for a scene package ({} bytes, the header has {})", name,
                         bytes.size(), sizeof(FileHeader));
    FileHeader header;
    std::memcpy(&header, bytes.data(), sizeof(header));
    if (header.magic != kMagic)
        return makeError(
            "{}: not a Tessera scene package (bad identifier; a text-mode "
            "transfer can cause this)",
            name);
    FileHeader zeroed = header;
    zeroed.headerHash = 0;
    if (hash64(std::as_bytes(std::span(&zeroed, 1))) != header.headerHash)
        return makeError("{}: header checksum mismatch (corrupt header)", name);
    if (header.major != kMajorVersion)
        return makeError("{}: package version {}.{} is not supported (this reader reads {}.x)",
                         name, header.major, header.minor, kMajorVersion);
    if (declaredSize && header.fileSize != *declaredSize)
        return makeError("{}: file is {} bytes but the header says {} (truncated or appended)",
                         name, *declaredSize, header.fileSize);
    if (bytes.size() > header.fileSize)
        return makeError("{}: {} bytes are more than the {} the header says the file has", name,
                         bytes.size(), header.fileSize);
    if (header.viewCount > kMaxViews)
        return makeError("{}: {} views exceed the limit of {}", name, header.viewCount, kMaxViews);
    if (header.chunkCount > kMaxChunks)
        return makeError("{}: {} chunks exceed the limit of {}", name, header.chunkCount,
                         kMaxChunks);
    const uint64_t tocSize = uint64_t{header.chunkCount} * sizeof(TocEntry);
    if (header.tocOffset < sizeof(FileHeader) || header.tocOffset % 8 != 0 ||
        !rangeInside(header.tocOffset, tocSize, header.fileSize))
        return makeError("{}: table of contents ({} entries at offset {}) lies outside the file",
                         name, header.chunkCount, header.tocOffset);
    if (!rangeInside(header.tocOffset, tocSize, bytes.size()))
        return makeError("{}: the {} bytes given end before the table of contents (bytes {}..{})",
                         name, bytes.size(), header.tocOffset, header.tocOffset + tocSize - 1);
    const auto tocBytes = bytes.subspan(header.tocOffset, tocSize);
    if (hash64(tocBytes) != header.tocHash)
        return makeError("{}: table of contents checksum mismatch", name);

    reader.m_header = header;
    reader.m_entries.resize(header.chunkCount);
    if (tocSize > 0) std::memcpy(reader.m_entries.data(), tocBytes.data(), tocSize);
    reader.m_verified = std::make_unique<std::atomic<uint8_t>[]>(header.chunkCount);

    uint64_t previousEnd = sizeof(FileHeader);
    uint64_t totalRaw = 0;
    uint32_t lastView = 0;
    for (size_t i = 0; i < reader.m_entries.size(); ++i) {
        const TocEntry& entry = reader.m_entries[i];
        TESSERA_CHECK(reader.validateEntry(i, previousEnd));
        previousEnd = entry.offset + entry.storedSize;
        if (addOverflows(totalRaw, entry.rawSize, totalRaw) || totalRaw > kMaxTotalRawSize)
            return reader.chunkError(
                i, fmt::format("total raw size exceeds {} bytes", kMaxTotalRawSize));
        if (entry.view != kSceneLevel) {
            if (entry.view < lastView)
                return reader.chunkError(i, fmt::format("view {} after view {}: chunks are not "
                                                        "grouped per view",
                                                        entry.view, lastView));
            lastView = entry.view;
        }
        if (isKnownChunkType(entry.type) &&
            !reader.m_index.emplace(indexKey(entry.type, entry.view), i).second)
            return reader.chunkError(i, "duplicate chunk of this type for this view");
    }
    return reader;
}

Status PackageReader::validateEntry(size_t index, uint64_t previousEnd) const {
    const TocEntry& e = m_entries[index];
    auto fail = [&](std::string what) -> Status { return chunkError(index, what); };
    if (e.offset % kChunkAlignment != 0)
        return fail(fmt::format("offset {} is not {}-byte aligned", e.offset, kChunkAlignment));
    if (!rangeInside(e.offset, e.storedSize, m_header.fileSize))
        return fail(fmt::format("{} bytes at offset {} lie outside the file ({} bytes)",
                                e.storedSize, e.offset, m_header.fileSize));
    if (e.offset < previousEnd)
        return fail(
            fmt::format("offset {} overlaps the previous chunk or header (ends at {}) "
                        "or the chunks are not sorted",
                        e.offset, previousEnd));
    const uint64_t tocEnd = m_header.tocOffset + uint64_t{m_header.chunkCount} * sizeof(TocEntry);
    const bool beforeToc =
        e.storedSize <= m_header.tocOffset && e.offset <= m_header.tocOffset - e.storedSize;
    if (!beforeToc && e.offset < tocEnd && m_header.chunkCount > 0)
        return fail("overlaps the table of contents");
    if (e.view != kSceneLevel && e.view >= m_header.viewCount)
        return fail(fmt::format("view index {} >= view count {}", e.view, m_header.viewCount));
    if (e.rawSize > kMaxChunkRawSize)
        return fail(
            fmt::format("raw size {} exceeds the limit of {}", e.rawSize, kMaxChunkRawSize));
    if (!isKnownChunkType(e.type)) {
        if (e.flags & kChunkRequired)
            return fail(
                fmt::format("unknown required chunk type {} (written by a newer "
                            "version?)",
                            e.type));
        return {};  // unknown optional chunk: skipped
    }
    const auto type = static_cast<ChunkType>(e.type);
    if (e.codec > kLastKnownCodec) return fail(fmt::format("unknown codec {}", e.codec));
    if (e.codec != static_cast<uint32_t>(expectedCodec(type, e.codec)))
        return fail(fmt::format("codec {} is not valid for this chunk type", codecName(e.codec)));
    if (isSceneLevelType(type) != (e.view == kSceneLevel))
        return fail(isSceneLevelType(type) ? "scene-level chunk has a view index"
                                           : "per-view chunk has no view index");
    const bool stored = e.codec == static_cast<uint32_t>(Codec::None) ||
                        e.codec == static_cast<uint32_t>(Codec::Json) ||
                        e.codec == static_cast<uint32_t>(Codec::Jpeg) ||
                        e.codec == static_cast<uint32_t>(Codec::Png);
    if (stored && e.rawSize != e.storedSize)
        return fail(fmt::format("raw size {} differs from stored size {} without compression",
                                e.rawSize, e.storedSize));
    if (type == ChunkType::LabelMap && e.elementCount > uint64_t{kMaxImageSide} * kMaxImageSide)
        return fail(
            fmt::format("label map of {} pixels exceeds {}^2", e.elementCount, kMaxImageSide));
    if ((type == ChunkType::LabelMap || type == ChunkType::ColourImage) &&
        e.storedSize >= kLargeChunkThreshold && e.offset % kLargeChunkAlignment != 0)
        return fail(fmt::format("large chunk offset {} is not {}-byte aligned", e.offset,
                                kLargeChunkAlignment));
    const Shape shape = shapeOf(type);
    // A 1.0 package's records have three labels, not four; only a 1.0 package may say so.
    const bool stride10 = m_header.minor == 0 && shape.stride10 != 0 && e.elementStride == shape.stride10;
    if (shape.stride != 0 && e.elementStride != shape.stride && !stride10)
        return fail(fmt::format("element stride {} (expected {})", e.elementStride, shape.stride));
    if (m_header.minor == 0 && type == ChunkType::DepthMeshes)
        return fail("a 1.0 package cannot hold depth meshes");
    uint64_t records = 0;
    if (mulOverflows(e.elementCount, e.elementStride, records) ||
        addOverflows(records, shape.headerBytes, records))
        return fail(fmt::format("element count {} overflows", e.elementCount));
    if (shape.exact ? e.rawSize != records : e.rawSize < records)
        return fail(fmt::format("raw size {} does not fit {} elements of {} bytes", e.rawSize,
                                e.elementCount, e.elementStride));
    return {};
}

std::string PackageReader::describe(size_t index) const {
    const TocEntry& e = m_entries[index];
    if (e.view == kSceneLevel)
        return fmt::format("{}: chunk {} ({})", m_name, index, chunkTypeName(e.type));
    return fmt::format("{}: chunk {} ({}, view {})", m_name, index, chunkTypeName(e.type), e.view);
}

Error PackageReader::chunkError(size_t index, std::string_view what) const {
    return makeError("{}: {}", describe(index), what);
}

std::optional<size_t> PackageReader::find(ChunkType type, uint32_t view) const {
    const auto it = m_index.find(indexKey(static_cast<uint32_t>(type), view));
    if (it == m_index.end()) return std::nullopt;
    return it->second;
}

Result<size_t> PackageReader::require(ChunkType type, uint32_t view) const {
    if (view != kSceneLevel && view >= viewCount())
        return makeError("{}: view {} does not exist ({} views)", m_name, view, viewCount());
    const auto index = find(type, view);
    if (!index) {
        if (view == kSceneLevel)
            return makeError("{}: no {} chunk", m_name, chunkTypeName(static_cast<uint32_t>(type)));
        return makeError("{}: view {} has no {} chunk", m_name, view,
                         chunkTypeName(static_cast<uint32_t>(type)));
    }
    return *index;
}

std::optional<uint64_t> PackageReader::superpixelCount(uint32_t view) const {
    const auto index = find(ChunkType::Superpixels, view);
    if (!index) return std::nullopt;
    return m_entries[*index].elementCount;
}

Status PackageReader::verifyHash(size_t index, std::span<const std::byte> stored) const {
    const uint64_t expected = m_entries[index].contentHash;
    const uint64_t actual = hash64(stored);
    if (actual != expected)
        return chunkError(index, fmt::format("content hash mismatch (stored {:016x}, "
                                             "computed {:016x})",
                                             expected, actual));
    return {};
}

Result<std::span<const std::byte>> PackageReader::storedBytes(size_t index) const {
    if (index >= m_entries.size()) return makeError("{}: chunk {} does not exist", m_name, index);
    const TocEntry& e = m_entries[index];
    std::span<const std::byte> stored;
    if (m_sparse) {
        const Provided& p = m_provided[index];
        if (!p.buffer) return makeError("{} not loaded", describe(index));
        stored = std::span(*p.buffer).subspan(p.offset, e.storedSize);  // checked when provided
    } else {
        stored = m_bytes.subspan(e.offset, e.storedSize);  // bounds checked at open
    }
    if (m_verified[index].load(std::memory_order_acquire) == 0) {
        TESSERA_CHECK(verifyHash(index, stored));
        m_verified[index].store(1, std::memory_order_release);
    }
    return stored;
}

bool PackageReader::loaded(size_t index) const {
    if (index >= m_entries.size()) return false;
    return !m_sparse || m_provided[index].buffer != nullptr;
}

Status PackageReader::provideChunk(size_t index, std::vector<std::byte> stored) {
    if (!m_sparse) return makeError("{}: chunks are provided to a sparse reader only", m_name);
    if (index >= m_entries.size()) return makeError("{}: chunk {} does not exist", m_name, index);
    const TocEntry& e = m_entries[index];
    if (stored.size() != e.storedSize)
        return chunkError(index, fmt::format("{} bytes provided, the table of contents says {}",
                                             stored.size(), e.storedSize));
    TESSERA_CHECK(verifyHash(index, stored));
    m_provided[index] = {std::make_shared<const std::vector<std::byte>>(std::move(stored)), 0};
    m_verified[index].store(1, std::memory_order_release);
    return {};
}

Status PackageReader::provideWebGroup(uint32_t group, std::vector<std::byte> bytes) {
    if (!m_sparse) return makeError("{}: chunks are provided to a sparse reader only", m_name);
    if (group >= m_webGroupSizes.size())
        return makeError("{}: web group {} does not exist ({} views)", m_name, group, viewCount());
    if (bytes.size() != m_webGroupSizes[group])
        return makeError("{}: {} has {} bytes, the table of contents says {}", m_name,
                         webGroupFileName(group), bytes.size(), m_webGroupSizes[group]);
    auto buffer = std::make_shared<const std::vector<std::byte>>(std::move(bytes));
    const std::span<const std::byte> all = *buffer;
    // Every hash first, so that a bad file provides nothing.
    for (size_t i = 0; i < m_entries.size(); ++i)
        if (m_webPlaces[i].group == group)
            TESSERA_CHECK(verifyHash(i, all.subspan(m_webPlaces[i].offset, m_entries[i].storedSize)));
    for (size_t i = 0; i < m_entries.size(); ++i)
        if (m_webPlaces[i].group == group) {
            m_provided[i] = {buffer, m_webPlaces[i].offset};
            m_verified[i].store(1, std::memory_order_release);
        }
    return {};
}

void PackageReader::dropChunk(size_t index) {
    if (!m_sparse || index >= m_entries.size()) return;
    m_provided[index] = {};
    m_verified[index].store(0, std::memory_order_release);
}

void PackageReader::dropWebGroup(uint32_t group) {
    if (!m_sparse) return;
    for (size_t i = 0; i < m_entries.size(); ++i)
        if (m_webPlaces[i].group == group) dropChunk(i);
}

Result<std::vector<std::byte>> PackageReader::rawBytes(size_t index) const {
    TESSERA_TRY(auto stored, storedBytes(index));
    const TocEntry& e = m_entries[index];
    if (e.codec == static_cast<uint32_t>(Codec::Zstd)) {
        auto raw = detail::zstdDecompress(stored, e.rawSize);
        if (!raw) return chunkError(index, raw.error().message);
        return std::move(raw).value();
    }
    if (e.codec == static_cast<uint32_t>(Codec::Draco))
        return chunkError(index, "Draco chunks decode through warpMeshes()");
    return std::vector<std::byte>(stored.begin(), stored.end());
}

}  // namespace tessera::format
