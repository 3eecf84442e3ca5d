#pragma once
// The pack stage as a stream: each view's chunks are encoded as soon as the view is final
// and go to the package's temporary file as soon as every view before it has gone (the
// package lays out views in index order); until then they wait, in memory up to
// `maxPendingBytes` (pendingBytes()), beyond it in an unnamed temporary file beside the
// package: the views are decided in space-filling-curve order, and where the names do not
// follow it most of the package could wait. The file is the one writePackage() writes for
// the same views, byte for byte, renamed into place atomically by finish(). For a shard
// package (Shard.h), `shard` is its record.

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "colmap/SpillFile.h"
#include "package/Pack.h"
#include "tessera/format/PackageStream.h"

namespace tessera::baker {

struct EncodedView {
    std::vector<format::EncodedChunk> chunks;
    std::array<uint32_t, kLabelCount> labelCounts{};  // superpixels per label
    uint64_t bytes() const;
};

class PackStream {
public:
    static constexpr uint64_t kMaxPendingBytes = uint64_t{256} << 20;

    static Result<PackStream> create(const std::filesystem::path& path, const Capture& capture,
                                     const nlohmann::json& options, size_t views,
                                     const std::optional<nlohmann::json>& shard,
                                     uint64_t maxPendingBytes = kMaxPendingBytes);

    // Encodes one final view (thread-safe: views may be encoded in parallel).
    static Result<EncodedView> encode(const PackInput& input, bool shard);

    // Hands over view `slot` (its index in the package); written now if every earlier slot
    // has been, else kept until they have.
    Status add(size_t slot, EncodedView view);
    // Label statistics, TOC and header; commits. Returns the package size.
    Result<uint64_t> finish();

    // The waiting views' bytes in memory, and those moved to the temporary file.
    uint64_t pendingBytes() const { return m_pendingBytes; }
    uint64_t spilledBytes() const { return m_spilledBytes; }

private:
    // A waiting view; once spilled, its chunks' bytes are in the temporary file, each at
    // spilledAt with its size.
    struct Pending {
        EncodedView view;
        std::vector<std::pair<uint64_t, uint64_t>> spilledAt;
    };

    PackStream(format::PackageStream stream, size_t views, std::filesystem::path folder, uint64_t maxPendingBytes)
        : m_stream(std::move(stream)), m_views(views), m_folder(std::move(folder)), m_maxPendingBytes(maxPendingBytes) {}
    Status spillLast();
    Status write(Pending& pending);

    format::PackageStream m_stream;
    size_t m_views = 0;
    size_t m_next = 0;  // the next slot to write
    std::map<size_t, Pending> m_pending;
    uint64_t m_pendingBytes = 0, m_spilledBytes = 0;
    std::filesystem::path m_folder;
    uint64_t m_maxPendingBytes = kMaxPendingBytes;
    std::optional<colmap::SpillFile> m_spill;
    format::LabelStatistics m_statistics;
};

}  // namespace tessera::baker
