#include "tessera/format/PackageWriter.h"

#include <tbb/parallel_for.h>

#include <cstring>

#include "ChunkCodecs.h"
#include "PackageLayout.h"
#include "tessera/core/ByteWriter.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Hash.h"

namespace tessera::format {
namespace {

using detail::alignmentFor;
using detail::asBytes;

using Chunk = EncodedChunk;

Chunk makeChunk(ChunkType type, uint32_t view, Codec codec, bool required,
                std::vector<std::byte> stored, uint64_t rawSize, uint64_t count, uint32_t stride) {
    Chunk chunk;
    chunk.entry.type = static_cast<uint32_t>(type);
    chunk.entry.flags = required ? kChunkRequired : 0;
    chunk.entry.codec = static_cast<uint32_t>(codec);
    chunk.entry.view = view;
    chunk.entry.storedSize = stored.size();
    chunk.entry.rawSize = rawSize;
    chunk.entry.elementCount = count;
    chunk.entry.elementStride = stride;
    chunk.stored = std::move(stored);
    return chunk;
}

template <class T>
Chunk recordChunk(ChunkType type, uint32_t view, bool required, const std::vector<T>& records,
                  int zstdLevel) {
    const auto raw = asBytes(records);
    std::vector<std::byte> stored = zstdLevel > 0 ? detail::zstdCompress(raw, zstdLevel)
                                                  : std::vector<std::byte>(raw.begin(), raw.end());
    return makeChunk(type, view, zstdLevel > 0 ? Codec::Zstd : Codec::None, required,
                     std::move(stored), raw.size(), records.size(), sizeof(T));
}

std::vector<std::byte> imageHeaderBytes(uint32_t width, uint32_t height) {
    ByteWriter out;
    out.write(ImageHeader{width, height, 0});
    return out.take();
}

Result<std::vector<Chunk>> viewChunks(const ViewContent& view, uint32_t index,
                                      const WriterOptions& options) {
    std::vector<Chunk> chunks;
    const CameraRecord& camera = view.camera;
    if (camera.name.size() > kMaxNameLength)
        return makeError("view {}: camera name longer than {} bytes", index, kMaxNameLength);
    {
        ByteWriter out;
        out.write(CameraHeader{camera.width, camera.height,
                               static_cast<uint32_t>(camera.name.size()), 0, camera.fx, camera.fy,
                               camera.cx, camera.cy, camera.rotation, camera.translation});
        out.append(std::as_bytes(std::span(camera.name.data(), camera.name.size())));
        const uint64_t size = out.size();
        chunks.push_back(makeChunk(ChunkType::Camera, index, Codec::None, true, out.take(), size, 1,
                                   sizeof(CameraHeader)));
    }
    if (view.image) {
        std::vector<std::byte> stored = imageHeaderBytes(view.image->width, view.image->height);
        stored.insert(stored.end(), view.image->bytes.begin(), view.image->bytes.end());
        const uint64_t size = stored.size();
        const Codec codec = view.image->codec == ImageCodec::Png ? Codec::Png : Codec::Jpeg;
        chunks.push_back(
            makeChunk(ChunkType::ColourImage, index, codec, true, std::move(stored), size, 1, 0));
    }
    if (view.labelMap) {
        const LabelMap& map = *view.labelMap;
        if (uint64_t{map.width} * map.height != map.ids.size())
            return makeError("view {}: label map {}x{} has {} ids", index, map.width, map.height,
                             map.ids.size());
        std::vector<std::byte> raw = imageHeaderBytes(map.width, map.height);
        const auto ids = asBytes(map.ids);
        raw.insert(raw.end(), ids.begin(), ids.end());
        chunks.push_back(makeChunk(ChunkType::LabelMap, index, Codec::Zstd, true,
                                   detail::zstdCompress(raw, options.zstdLevel), raw.size(),
                                   map.ids.size(), sizeof(uint32_t)));
    }
    if (view.superpixels)
        chunks.push_back(recordChunk(ChunkType::Superpixels, index, true, *view.superpixels, 0));
    if (view.labels) chunks.push_back(recordChunk(ChunkType::Labels, index, true, *view.labels, 0));
    if (view.depthSamples)
        chunks.push_back(recordChunk(ChunkType::DepthSamples, index, false, *view.depthSamples,
                                     options.zstdLevel));
    if (view.warpMeshes) {
        const WarpMeshes& meshes = *view.warpMeshes;
        ByteWriter out;
        out.write(WarpMeshHeader{static_cast<uint32_t>(meshes.ranges.size()),
                                 static_cast<uint32_t>(meshes.vertices.size()),
                                 static_cast<uint32_t>(meshes.triangles.size()),
                                 static_cast<uint32_t>(options.dracoPositionBits)});
        out.append(asBytes(meshes.ranges));
        TESSERA_TRY(auto draco, detail::dracoEncode(meshes.vertices, meshes.triangles,
                                                    options.dracoPositionBits));
        out.append(draco);
        const uint64_t rawSize = sizeof(WarpMeshHeader) +
                                 meshes.ranges.size() * sizeof(WarpMeshRange) +
                                 meshes.vertices.size() * 8 + meshes.triangles.size() * 12;
        chunks.push_back(makeChunk(ChunkType::WarpMeshes, index, Codec::Draco, true, out.take(),
                                   rawSize, meshes.ranges.size(), sizeof(WarpMeshRange)));
    }
    if (view.likelihoodTerms)
        chunks.push_back(recordChunk(ChunkType::LikelihoodTerms, index, false,
                                     *view.likelihoodTerms, options.zstdLevel));
    if (view.depthMeshes) {
        // Required: a MESH label cannot be drawn without it (a reader that skipped it would
        // draw those superpixels wrongly, not fail).
        const DepthMeshes& meshes = *view.depthMeshes;
        ByteWriter out;
        out.write(DepthMeshHeader{static_cast<uint32_t>(meshes.meshes.size()),
                                  static_cast<uint32_t>(meshes.depths.size()), meshes.cellSize, 0});
        out.append(asBytes(meshes.meshes));
        out.append(asBytes(meshes.depths));
        const std::vector<std::byte> raw = out.take();
        chunks.push_back(makeChunk(ChunkType::DepthMeshes, index, Codec::Zstd, true,
                                   detail::zstdCompress(raw, std::max(1, options.zstdLevel)), raw.size(),
                                   meshes.meshes.size(), sizeof(DepthMeshRecord)));
    }
    return chunks;
}

}  // namespace

Result<std::vector<EncodedChunk>> encodeViewChunks(const ViewContent& view, uint32_t index,
                                                   const WriterOptions& options) {
    return viewChunks(view, index, options);
}

Result<EncodedChunk> encodeMetadataChunk(const nlohmann::json& metadata) {
    // Sorted keys: deterministic. dump() throws on strings that are not UTF-8 (an image
    // name from a COLMAP model can be any bytes): an error, not an escaped exception.
    std::string text;
    try {
        text = metadata.dump();
    } catch (const nlohmann::json::exception& e) {
        return makeError("metadata cannot be written as JSON: {}", e.what());
    }
    const auto bytes = std::as_bytes(std::span(text.data(), text.size()));
    return makeChunk(ChunkType::Metadata, kSceneLevel, Codec::Json, true,
                     {bytes.begin(), bytes.end()}, bytes.size(), 0, 0);
}

EncodedChunk encodeLabelStatisticsChunk(const LabelStatistics& statistics) {
    return recordChunk(ChunkType::LabelStatistics, kSceneLevel, false, statistics, 0);
}

uint32_t PackageWriter::addView(ViewContent view) {
    m_views.emplace_back(std::move(view));
    return static_cast<uint32_t>(m_views.size() - 1);
}

uint32_t PackageWriter::addEncodedView(std::vector<EncodedChunk> chunks) {
    const auto index = static_cast<uint32_t>(m_views.size());
    for (EncodedChunk& chunk : chunks) chunk.entry.view = index;
    m_views.emplace_back(std::move(chunks));
    return index;
}

void PackageWriter::addRawChunk(uint32_t type, uint32_t flags, Codec codec, uint32_t view,
                                std::vector<std::byte> stored, uint64_t rawSize,
                                uint64_t elementCount, uint32_t elementStride) {
    RawChunk chunk;
    chunk.entry = TocEntry{type,
                           flags,
                           static_cast<uint32_t>(codec),
                           view,
                           0,
                           stored.size(),
                           rawSize,
                           elementCount,
                           elementStride,
                           0,
                           0};
    chunk.stored = std::move(stored);
    m_rawChunks.push_back(std::move(chunk));
}

Result<std::vector<std::byte>> PackageWriter::serialize() const {
    std::vector<Chunk> chunks;
    if (m_metadata) {
        TESSERA_TRY(auto chunk, encodeMetadataChunk(*m_metadata));
        chunks.push_back(std::move(chunk));
    }
    auto appendRaw = [&](uint32_t view) {
        for (const RawChunk& raw : m_rawChunks)
            if (raw.entry.view == view) chunks.push_back(Chunk{raw.entry, raw.stored});
    };
    // Views encode independently (zstd, Draco): in parallel, then laid out in view order,
    // so the bytes do not depend on the thread count.
    std::vector<std::optional<Result<std::vector<Chunk>>>> encoded(m_views.size());
    tbb::parallel_for(size_t{0}, m_views.size(), [&](size_t v) {
        if (const auto* content = std::get_if<ViewContent>(&m_views[v]))
            encoded[v].emplace(viewChunks(*content, static_cast<uint32_t>(v), m_options));
        else
            encoded[v].emplace(std::get<std::vector<EncodedChunk>>(m_views[v]));
    });
    for (uint32_t v = 0; v < m_views.size(); ++v) {
        TESSERA_TRY(auto own, std::move(*encoded[v]));
        for (Chunk& chunk : own) chunks.push_back(std::move(chunk));
        appendRaw(v);
    }
    if (m_statistics) chunks.push_back(encodeLabelStatisticsChunk(*m_statistics));
    appendRaw(kSceneLevel);
    for (const RawChunk& raw : m_rawChunks)
        if (raw.entry.view != kSceneLevel && raw.entry.view >= m_views.size())
            chunks.push_back(Chunk{raw.entry, raw.stored});  // bad views: for reader tests

    // Layout: header, TOC, then the chunks in order, each aligned.
    const uint64_t tocOffset = sizeof(FileHeader);
    uint64_t cursor = tocOffset + chunks.size() * sizeof(TocEntry);
    for (Chunk& chunk : chunks) {
        const uint64_t alignment = alignmentFor(chunk.entry);
        cursor = (cursor + alignment - 1) / alignment * alignment;
        chunk.entry.offset = cursor;
        chunk.entry.contentHash = hash64(chunk.stored);
        cursor += chunk.stored.size();
    }
    const uint64_t fileSize = (cursor + kChunkAlignment - 1) / kChunkAlignment * kChunkAlignment;

    std::vector<std::byte> file(fileSize, std::byte{0});
    std::vector<TocEntry> toc;
    for (const Chunk& chunk : chunks) {
        toc.push_back(chunk.entry);
        if (!chunk.stored.empty())
            std::memcpy(file.data() + chunk.entry.offset, chunk.stored.data(), chunk.stored.size());
    }
    const auto tocBytes = asBytes(toc);
    if (!tocBytes.empty()) std::memcpy(file.data() + tocOffset, tocBytes.data(), tocBytes.size());

    const FileHeader header = detail::makeHeader(fileSize, static_cast<uint32_t>(chunks.size()),
                                                 static_cast<uint32_t>(m_views.size()), tocBytes);
    std::memcpy(file.data(), &header, sizeof(header));
    return file;
}

Status PackageWriter::write(const std::filesystem::path& path) const {
    TESSERA_TRY(auto bytes, serialize());
    TESSERA_TRY(auto file, AtomicFile::create(path));
    TESSERA_CHECK(file.write(bytes));
    return file.commit();
}

}  // namespace tessera::format
