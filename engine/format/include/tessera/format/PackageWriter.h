#pragma once
// PackageWriter: assembles a .tpk scene package. Deterministic: the same content gives the
// same bytes (no timestamps, fixed zstd level, fixed Draco options). Chunks are laid out
// metadata first, then each view's chunks together, then scene-level statistics.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <variant>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/format/PackageTypes.h"

namespace tessera::format {

struct WriterOptions {
    int zstdLevel = 9;
    int dracoPositionBits = 16;  // quantisation of warp-mesh positions
};

// One chunk as the writer stores it: its TOC entry (offset and content hash are filled in
// at layout) and its stored bytes.
struct EncodedChunk {
    TocEntry entry{};
    std::vector<std::byte> stored;
};

// A view's chunks, encoded exactly as PackageWriter lays them out for view `index`. What a
// sharded bake stores and a merge copies without decoding (Draco would not re-encode
// decoded vertices to the same bytes).
Result<std::vector<EncodedChunk>> encodeViewChunks(const ViewContent& view, uint32_t index,
                                                   const WriterOptions& options = {});

// The scene-level chunks as PackageWriter encodes them.
Result<EncodedChunk> encodeMetadataChunk(const nlohmann::json& metadata);
EncodedChunk encodeLabelStatisticsChunk(const LabelStatistics& statistics);

class PackageWriter {
public:
    explicit PackageWriter(WriterOptions options = {}) : m_options(options) {}

    void setMetadata(nlohmann::json metadata) { m_metadata = std::move(metadata); }
    // Returns the new view's index.
    uint32_t addView(ViewContent view);
    // A view given as already-encoded chunks (from encodeViewChunks, or copied out of
    // another package): laid out exactly as addView lays out its own, their view fields
    // set to the new index. Returns that index.
    uint32_t addEncodedView(std::vector<EncodedChunk> chunks);
    void setLabelStatistics(LabelStatistics statistics) { m_statistics = std::move(statistics); }

    // An extra chunk with already-encoded bytes (forward compatibility, tests). view is a
    // view index or kSceneLevel; it is placed with that view's chunks.
    void addRawChunk(uint32_t type, uint32_t flags, Codec codec, uint32_t view,
                     std::vector<std::byte> stored, uint64_t rawSize, uint64_t elementCount = 0,
                     uint32_t elementStride = 0);

    // Encodes everything. Errors when the content is inconsistent (e.g. a label map whose
    // id count is not width*height) or an encoder fails.
    Result<std::vector<std::byte>> serialize() const;
    // serialize() written atomically (temp file, fsync, rename).
    Status write(const std::filesystem::path& path) const;

private:
    struct RawChunk {
        TocEntry entry;
        std::vector<std::byte> stored;
    };

    WriterOptions m_options;
    std::optional<nlohmann::json> m_metadata;
    std::vector<std::variant<ViewContent, std::vector<EncodedChunk>>> m_views;
    std::optional<LabelStatistics> m_statistics;
    std::vector<RawChunk> m_rawChunks;
};

}  // namespace tessera::format
