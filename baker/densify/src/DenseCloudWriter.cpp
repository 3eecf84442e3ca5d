#include "densify/DenseCloudWriter.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace tessera::densify {

namespace fs = std::filesystem;

namespace {

constexpr size_t kFlushBytes = 1 << 20;

// Reads `size` bytes at `offset` of an open descriptor.
Status readAt(int fd, uint64_t offset, std::span<std::byte> out, const fs::path& name) {
    size_t done = 0;
    while (done < out.size()) {
        const ssize_t n = ::pread(fd, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return makeError("{}: reading the temporary back failed: {}", name.string(), std::strerror(errno));
        done += static_cast<size_t>(n);
    }
    return {};
}

// Whether the first `size` bytes of the temporary are exactly the file at `path`.
Result<bool> sameAsExisting(const AtomicFile& temp, uint64_t size, const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) != size || ec) return false;
    TESSERA_TRY(const MappedFile existing, MappedFile::open(path));
    std::vector<std::byte> chunk(kFlushBytes);
    for (uint64_t at = 0; at < size; at += chunk.size()) {
        const size_t n = static_cast<size_t>(std::min<uint64_t>(chunk.size(), size - at));
        TESSERA_CHECK(readAt(temp.descriptor(), at, std::span(chunk).first(n), path));
        if (std::memcmp(chunk.data(), existing.bytes().data() + at, n) != 0) return false;
        existing.dropPages();
    }
    return true;
}

// Commits the temporary over `path` unless its `size` bytes are what `path` holds already.
Status commitUnlessSame(AtomicFile& temp, uint64_t size, const fs::path& path) {
    TESSERA_TRY(const bool same, sameAsExisting(temp, size, path));
    if (same) return {};  // the temporary is discarded with its object
    return temp.commit();
}

}  // namespace

Result<DenseCloudWriter> DenseCloudWriter::create(const fs::path& ply) {
    TESSERA_TRY(AtomicFile vis, AtomicFile::create(fs::path(ply) += ".vis"));
    // Never committed: a scratch file beside the output, gone with the object.
    TESSERA_TRY(AtomicFile vertices, AtomicFile::create(ply));
    DenseCloudWriter writer(ply, std::move(vis), std::move(vertices));
    writer.m_visBuffer.write<uint64_t>(0);  // the point count, written by finish()
    return writer;
}

DenseCloudWriter::DenseCloudWriter(fs::path ply, AtomicFile vis, AtomicFile vertices)
    : m_ply(std::move(ply)), m_vis(std::move(vis)), m_vertices(std::move(vertices)) {}

void DenseCloudWriter::add(const FusedPoint& point) {
    if (!m_status.ok()) return;
    m_visBuffer.write<uint32_t>(static_cast<uint32_t>(point.visibleIn.size()));
    for (uint32_t index : point.visibleIn) m_visBuffer.write<uint32_t>(index);
    for (int i = 0; i < 3; ++i) m_vertexBuffer.write<float>(point.position[i]);
    for (uint8_t c : point.rgb) m_vertexBuffer.write<uint8_t>(c);
    ++m_points;
    flush(false);
}

void DenseCloudWriter::flush(bool force) {
    if (m_status.ok() && (force || m_visBuffer.size() >= kFlushBytes)) {
        m_status = m_vis.write(m_visBuffer.bytes());
        m_visBytes += m_visBuffer.size();
        m_visBuffer.bytes().clear();
    }
    if (m_status.ok() && (force || m_vertexBuffer.size() >= kFlushBytes)) {
        m_status = m_vertices.write(m_vertexBuffer.bytes());
        m_vertexBytes += m_vertexBuffer.size();
        m_vertexBuffer.bytes().clear();
    }
}

Status DenseCloudWriter::finish() {
    flush(true);
    TESSERA_CHECK(m_status);
    ByteWriter count;
    count.write<uint64_t>(m_points);
    TESSERA_CHECK(m_vis.writeAt(0, count.bytes()));
    TESSERA_CHECK(commitUnlessSame(m_vis, m_visBytes, fs::path(m_ply) += ".vis"));

    TESSERA_TRY(AtomicFile ply, AtomicFile::create(m_ply));
    const std::string header = fmt::format(
        "ply\nformat binary_little_endian 1.0\ncomment written by tessera-bake densify\n"
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n",
        m_points);
    TESSERA_CHECK(ply.write(std::as_bytes(std::span(header.data(), header.size()))));
    std::vector<std::byte> chunk(kFlushBytes);
    for (uint64_t at = 0; at < m_vertexBytes; at += chunk.size()) {
        const size_t n = static_cast<size_t>(std::min<uint64_t>(chunk.size(), m_vertexBytes - at));
        TESSERA_CHECK(readAt(m_vertices.descriptor(), at, std::span(chunk).first(n), m_ply));
        TESSERA_CHECK(ply.write(std::span(chunk).first(n)));
    }
    return commitUnlessSame(ply, header.size() + m_vertexBytes, m_ply);
}

Status writeDenseCloud(const fs::path& ply, const std::vector<FusedPoint>& points) {
    TESSERA_TRY(DenseCloudWriter writer, DenseCloudWriter::create(ply));
    for (const FusedPoint& p : points) writer.add(p);
    return writer.finish();
}

}  // namespace tessera::densify
