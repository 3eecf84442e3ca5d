#include "pipeline/PackStream.h"

#include "pipeline/Shard.h"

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
                                      const std::optional<nlohmann::json>& shard) {
    nlohmann::json metadata = packageMetadata(capture, options);
    if (shard) metadata["shard"] = *shard;
    TESSERA_TRY(auto meta, format::encodeMetadataChunk(metadata));
    const uint64_t chunks = 2 + uint64_t{kChunksPerView} * views;
    if (chunks > format::kMaxChunks || views > format::kMaxViews)
        return makeError("{}: {} views are more than a package holds ({})", path.string(), views, format::kMaxViews);
    TESSERA_TRY(auto stream, format::PackageStream::create(path, static_cast<uint32_t>(chunks),
                                                           static_cast<uint32_t>(views)));
    TESSERA_CHECK(stream.append(meta));
    return PackStream(std::move(stream), views);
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
    m_pending.emplace(slot, std::move(view));
    // Write every view that is now next in line.
    for (auto it = m_pending.find(m_next); it != m_pending.end(); it = m_pending.find(m_next)) {
        for (auto& chunk : it->second.chunks) {
            chunk.entry.view = static_cast<uint32_t>(m_next);
            TESSERA_CHECK(m_stream.append(chunk));
        }
        format::ViewLabelCounts counts{};
        counts.view = static_cast<uint32_t>(m_next);
        counts.counts = it->second.labelCounts;
        m_statistics.push_back(counts);
        m_pendingBytes -= it->second.bytes();
        m_pending.erase(it);
        ++m_next;
    }
    return {};
}

Result<uint64_t> PackStream::finish() {
    if (m_next != m_views)
        return makeError("package stream: {} of {} views written", m_next, m_views);
    TESSERA_CHECK(m_stream.append(format::encodeLabelStatisticsChunk(m_statistics)));
    return m_stream.finish();
}

}  // namespace tessera::baker
