#pragma once
// The pack stage as a stream: each view's chunks are encoded as soon as the view is final
// and go to the package's temporary file as soon as every view before it has gone (the
// package lays out views in index order); until then they wait in memory (pendingBytes()).
// The file is the one writePackage() writes for the same views, byte for byte, renamed into
// place atomically by finish(). For a shard package (Shard.h), `shard` is its record.

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "pipeline/Pack.h"
#include "tessera/format/PackageStream.h"

namespace tessera::baker {

struct EncodedView {
    std::vector<format::EncodedChunk> chunks;
    std::array<uint32_t, kLabelCount> labelCounts{};  // superpixels per label
    uint64_t bytes() const;
};

class PackStream {
public:
    static Result<PackStream> create(const std::filesystem::path& path, const Capture& capture,
                                     const nlohmann::json& options, size_t views,
                                     const std::optional<nlohmann::json>& shard);

    // Encodes one final view (thread-safe: views may be encoded in parallel).
    static Result<EncodedView> encode(const PackInput& input, bool shard);

    // Hands over view `slot` (its index in the package); written now if every earlier slot
    // has been, else kept until they have.
    Status add(size_t slot, EncodedView view);
    // Label statistics, TOC and header; commits. Returns the package size.
    Result<uint64_t> finish();

    uint64_t pendingBytes() const { return m_pendingBytes; }

private:
    PackStream(format::PackageStream stream, size_t views) : m_stream(std::move(stream)), m_views(views) {}

    format::PackageStream m_stream;
    size_t m_views = 0;
    size_t m_next = 0;  // the next slot to write
    std::map<size_t, EncodedView> m_pending;
    uint64_t m_pendingBytes = 0;
    format::LabelStatistics m_statistics;
};

}  // namespace tessera::baker
