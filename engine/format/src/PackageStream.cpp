#include "tessera/format/PackageStream.h"

#include "PackageLayout.h"

namespace tessera::format {
namespace {

Status writeZeros(AtomicFile& file, uint64_t count) {
    static const std::vector<std::byte> zeros(1 << 16, std::byte{0});
    while (count > 0) {
        const uint64_t n = std::min<uint64_t>(count, zeros.size());
        TESSERA_CHECK(file.write(std::span(zeros.data(), n)));
        count -= n;
    }
    return {};
}

}  // namespace

PackageStream::PackageStream(AtomicFile file, uint32_t chunkCount, uint32_t viewCount)
    : m_file(std::move(file)), m_chunkCount(chunkCount), m_viewCount(viewCount) {}

Result<PackageStream> PackageStream::create(const std::filesystem::path& path, uint32_t chunkCount,
                                            uint32_t viewCount) {
    if (chunkCount > kMaxChunks)
        return makeError("{}: {} chunks exceed the limit of {}", path.string(), chunkCount, kMaxChunks);
    TESSERA_TRY(auto file, AtomicFile::create(path));
    PackageStream stream(std::move(file), chunkCount, viewCount);
    stream.m_toc.reserve(chunkCount);
    // Header and TOC as zeros for now: the chunks follow them.
    stream.m_cursor = sizeof(FileHeader) + uint64_t{chunkCount} * sizeof(TocEntry);
    TESSERA_CHECK(writeZeros(stream.m_file, stream.m_cursor));
    return stream;
}

Status PackageStream::append(const EncodedChunk& chunk) {
    if (m_toc.size() >= m_chunkCount)
        return makeError("package stream: more than the {} chunks announced", m_chunkCount);
    TocEntry entry = chunk.entry;
    const uint64_t offset = detail::alignUp(m_cursor, detail::alignmentFor(entry));
    TESSERA_CHECK(writeZeros(m_file, offset - m_cursor));
    entry.offset = offset;
    entry.storedSize = chunk.stored.size();
    entry.contentHash = hash64(chunk.stored);
    TESSERA_CHECK(m_file.write(chunk.stored));
    m_cursor = offset + chunk.stored.size();
    m_toc.push_back(entry);
    return {};
}

Result<uint64_t> PackageStream::finish() {
    if (m_toc.size() != m_chunkCount)
        return makeError("package stream: {} chunks written, {} announced", m_toc.size(), m_chunkCount);
    const uint64_t fileSize = detail::alignUp(m_cursor, kChunkAlignment);
    TESSERA_CHECK(writeZeros(m_file, fileSize - m_cursor));
    const auto tocBytes = std::as_bytes(std::span(m_toc));
    if (!tocBytes.empty()) TESSERA_CHECK(m_file.writeAt(sizeof(FileHeader), tocBytes));
    const FileHeader header = detail::makeHeader(fileSize, m_chunkCount, m_viewCount, tocBytes);
    TESSERA_CHECK(m_file.writeAt(0, std::as_bytes(std::span(&header, 1))));
    TESSERA_CHECK(m_file.commit());
    return fileSize;
}

}  // namespace tessera::format
