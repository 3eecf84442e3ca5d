#pragma once
// PackageReader: reads a .tpk scene package. Safe for untrusted input: open() validates the
// header and table of contents (bounds, alignment, order, overlaps, versions, codecs, view
// indices, caps) without decoding anything; each chunk is decoded on request, its hash is
// verified on first use and its content checked (finite values, ids and indices in range,
// sizes consistent) before it is returned. Errors name the file, the chunk and the problem.
// Thread-safe after open(): several threads may decode different (or the same) chunks.
// A view's chunks are decoded without touching other views' bytes.
//
// A sparse reader (fromHead) starts from the header and TOC alone, validated as open() does,
// and is given chunks as they arrive (a browser fetching them over HTTP): decoding a chunk
// that has not been provided fails with "<name>: chunk 7 (IMAGE, view 2) not loaded".
// Providing and dropping chunks must not race with decoding.

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "tessera/core/FileIO.h"
#include "tessera/core/Result.h"
#include "tessera/format/PackageTypes.h"
#include "tessera/format/WebChunkGroups.h"

namespace tessera::format {

class PackageReader {
public:
    // Maps the file and validates its structure.
    static Result<PackageReader> open(const std::filesystem::path& path);
    // Validates bytes held in memory (tests, fuzzing); `name` appears in errors.
    static Result<PackageReader> fromBytes(std::vector<std::byte> bytes,
                                           std::string name = "<memory>");
    // A sparse reader from the package's first bytes: at least [0, end of the TOC) and no
    // more than the whole file. `fileSize`, when known, must match the header's.
    static Result<PackageReader> fromHead(std::vector<std::byte> head,
                                          std::optional<uint64_t> fileSize,
                                          std::string name = "<memory>");

    // Sparse readers only. Provides chunk `index`'s stored bytes; they must have the size and
    // content hash its TOC entry gives (checked here, so a bad download fails at once).
    Status provideChunk(size_t index, std::vector<std::byte> stored);
    // Provides every chunk of web group `group` (WebChunkGroups.h) from that group file's
    // bytes, which must have the size the TOC gives; nothing is provided on an error.
    Status provideWebGroup(uint32_t group, std::vector<std::byte> bytes);
    // Forgets a chunk's bytes (a no-op for a chunk not loaded); decoded values stay valid.
    void dropChunk(size_t index);
    void dropWebGroup(uint32_t group);
    bool sparse() const { return m_sparse; }
    // Whether chunk `index`'s bytes are at hand (always, for a reader of the whole file).
    bool loaded(size_t index) const;

    const FileHeader& header() const { return m_header; }
    uint32_t viewCount() const { return m_header.viewCount; }
    uint64_t fileSize() const { return m_header.fileSize; }
    const std::string& name() const { return m_name; }
    // The whole file (mapped or owned), for checks that read every byte; a sparse reader's
    // head only.
    std::span<const std::byte> fileBytes() const { return m_bytes; }
    // Every TOC entry, in file order (unknown optional chunks included).
    const std::vector<TocEntry>& entries() const { return m_entries; }
    // Index of the chunk of `type` for `view` (kSceneLevel for scene-level), if present.
    std::optional<size_t> find(ChunkType type, uint32_t view) const;
    bool has(ChunkType type, uint32_t view) const { return find(type, view).has_value(); }

    Result<nlohmann::json> metadata() const;
    Result<CameraRecord> camera(uint32_t view) const;
    Result<ColourImage> colourImage(uint32_t view) const;
    Result<LabelMap> labelMap(uint32_t view) const;
    Result<std::vector<SuperpixelRecord>> superpixels(uint32_t view) const;
    Result<std::vector<uint8_t>> labels(uint32_t view) const;
    Result<std::vector<DepthSample>> depthSamples(uint32_t view) const;
    Result<WarpMeshes> warpMeshes(uint32_t view) const;
    Result<std::vector<LikelihoodTerm>> likelihoodTerms(uint32_t view) const;
    // The view's MESH grids; none (not an error) when the view has no DEPTH_MESHES chunk.
    Result<std::optional<DepthMeshes>> depthMeshes(uint32_t view) const;
    // The likelihood terms held by chunk `index`, whatever its type says (a shard package
    // stores them under a type of its own), with the checks likelihoodTerms() makes except
    // that target views must be below `targetViews` (the views of the whole bake).
    Result<std::vector<LikelihoodTerm>> likelihoodTermsAt(size_t index, uint32_t targetViews) const;
    Result<LabelStatistics> labelStatistics() const;

    // A chunk's stored bytes after hash verification (a span into the mapping).
    Result<std::span<const std::byte>> storedBytes(size_t index) const;
    // A chunk's bytes after the codec is undone (None/Zstd/Json/Jpeg/Png; not Draco).
    Result<std::vector<std::byte>> rawBytes(size_t index) const;

    // "scene.tpk: chunk 3 (CAMERA, view 1)" for error messages.
    std::string describe(size_t index) const;

private:
    PackageReader() = default;
    // `declaredSize`: the size the file must have (the bytes held, unless sparse).
    static Result<PackageReader> validate(PackageReader reader, std::optional<uint64_t> declaredSize);
    Status validateEntry(size_t index, uint64_t previousEnd) const;
    // Checks stored bytes against chunk `index`'s content hash.
    Status verifyHash(size_t index, std::span<const std::byte> stored) const;
    Result<size_t> require(ChunkType type, uint32_t view) const;
    Error chunkError(size_t index, std::string_view what) const;
    // Superpixel count of a view from its TOC entry (no decode), if the chunk exists.
    std::optional<uint64_t> superpixelCount(uint32_t view) const;

    std::string m_name;
    std::optional<MappedFile> m_file;
    std::vector<std::byte> m_owned;
    std::span<const std::byte> m_bytes;
    FileHeader m_header{};
    std::vector<TocEntry> m_entries;
    std::unordered_map<uint64_t, size_t> m_index;  // (type << 32 | view) -> entry
    // Per entry: 1 once its hash has been verified (benign race: verification is pure).
    std::unique_ptr<std::atomic<uint8_t>[]> m_verified;
    // A sparse reader's chunks: per entry, the buffer holding its bytes (a chunk's own or a
    // whole web group's, shared by the group's chunks) and where they start in it.
    struct Provided {
        std::shared_ptr<const std::vector<std::byte>> buffer;
        uint64_t offset = 0;
    };
    bool m_sparse = false;
    std::shared_ptr<const std::vector<std::byte>> m_head;  // sparse: the bytes m_bytes views
    std::vector<Provided> m_provided;
    std::vector<WebChunkPlace> m_webPlaces;  // sparse: each entry's place in the web groups
    std::vector<uint64_t> m_webGroupSizes;   // sparse: bytes of each web group file
};

}  // namespace tessera::format
