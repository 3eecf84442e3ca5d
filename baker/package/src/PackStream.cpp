#include "package/PackStream.h"

#include "shard/Shard.h"

namespace tessera::baker {
namespace {

// packView() fills every optional of a view (camera, image, label map, superpixels,
// labels, depth samples, warp meshes, likelihood terms, depth meshes): the TOC's size is
// known up front.
constexpr uint32_t kChunksPerView = 9;

}  // namespace

uint64_t EncodedView::bytes() const {
    uint64_t total = 0;
    for (const auto& c : chunks) total += c.stored.capacity();
    return total;
}

Result<PackStream> PackStream::create(const std::filesystem::path& path, const Capture& capture,
                                      const nlohmann::json& options, size_t views,
                                      const std::optional<nlohmann::json>& shard, uint64_t maxPendingBytes) {
    nlohmann::json metadata = packageMetadata(capture, options);
    if (shard) metadata["shard"] = *shard;
    TESSERA_TRY(auto meta, format::encodeMetadataChunk(metadata));
    const uint64_t chunks = 2 + uint64_t{kChunksPerView} * views;
    if (chunks > format::kMaxChunks || views > format::kMaxViews)
        return makeError("{}: {} views are more than a package holds ({})", path.string(), views, format::kMaxViews);
    TESSERA_TRY(auto stream, format::PackageStream::create(path, static_cast<uint32_t>(chunks),
                                                           static_cast<uint32_t>(views)));
    TESSERA_CHECK(stream.append(meta));
    const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    return PackStream(std::move(stream), views, folder, maxPendingBytes);
}

Result<EncodedView> PackStream::encode(const PackInput& input, bool shard) {
    TESSERA_TRY(auto content, packView(input));
    EncodedView out;
    for (uint8_t l : *content.labels) ++out.labelCounts[l];
    // The view index in the entries is set when the view is written.
    TESSERA_TRY(out.chunks, format::encodeViewChunks(content, 0));
    if (out.chunks.size() != kChunksPerView)
        return makeError("{}: {} chunks encoded, the package expects {}", input.view->name, out.chunks.size(),
                         kChunksPerView);
    if (shard)
        for (auto& chunk : out.chunks)
            if (chunk.entry.type == static_cast<uint32_t>(format::ChunkType::LikelihoodTerms)) {
                chunk.entry.type = kShardLikelihoodTermsType;
                chunk.entry.flags = 0;
            }
    return out;
}

Status PackStream::add(size_t slot, EncodedView view) {
    if (slot < m_next || slot >= m_views || m_pending.count(slot))
        return makeError("package stream: view {} handed over twice or out of range", slot);
    m_pendingBytes += view.bytes();
    m_pending.emplace(slot, Pending{std::move(view), {}});
    // Write every view that is now next in line.
    for (auto it = m_pending.find(m_next); it != m_pending.end(); it = m_pending.find(m_next)) {
        TESSERA_CHECK(write(it->second));
        m_pending.erase(it);
        ++m_next;
    }
    // Over the limit, the views needed last go to the temporary file first.
    while (m_pendingBytes > m_maxPendingBytes) TESSERA_CHECK(spillLast());
    return {};
}

Status PackStream::spillLast() {
    for (auto it = m_pending.rbegin(); it != m_pending.rend(); ++it) {
        Pending& p = it->second;
        if (!p.spilledAt.empty()) continue;
        if (!m_spill) {
            TESSERA_TRY(colmap::SpillFile file,
                        colmap::SpillFile::create(m_folder, "the package's views waiting for those before them"));
            m_spill.emplace(std::move(file));
        }
        const uint64_t bytes = p.view.bytes();
        for (auto& chunk : p.view.chunks) {
            p.spilledAt.emplace_back(m_spill->size(), chunk.stored.size());
            TESSERA_CHECK(m_spill->append(chunk.stored));
            std::vector<std::byte>().swap(chunk.stored);  // the entry keeps the size
        }
        m_pendingBytes -= bytes;
        m_spilledBytes += bytes;
        return {};
    }
    return {};  // every waiting view is in the file already
}

Status PackStream::write(Pending& p) {
    for (size_t c = 0; c < p.view.chunks.size(); ++c) {
        format::EncodedChunk& chunk = p.view.chunks[c];
        if (!p.spilledAt.empty()) {
            chunk.stored.resize(p.spilledAt[c].second);
            TESSERA_CHECK(m_spill->readAt(p.spilledAt[c].first, chunk.stored));
        }
        chunk.entry.view = static_cast<uint32_t>(m_next);
        TESSERA_CHECK(m_stream.append(chunk));
        if (!p.spilledAt.empty()) std::vector<std::byte>().swap(chunk.stored);
    }
    format::ViewLabelCounts counts{};
    counts.view = static_cast<uint32_t>(m_next);
    counts.counts = p.view.labelCounts;
    m_statistics.push_back(counts);
    if (p.spilledAt.empty()) m_pendingBytes -= p.view.bytes();
    return {};
}

Result<uint64_t> PackStream::finish() {
    if (m_next != m_views)
        return makeError("package stream: {} of {} views written", m_next, m_views);
    TESSERA_CHECK(m_stream.append(format::encodeLabelStatisticsChunk(m_statistics)));
    return m_stream.finish();
}

}  // namespace tessera::baker
