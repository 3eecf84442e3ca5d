#include "colmap/SpillFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

constexpr size_t kBufferBytes = size_t{1} << 20;

}  // namespace

Result<SpillFile> SpillFile::create(const fs::path& folder, std::string what) {
    int fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd < 0) {
        std::string name = (folder / ".tessera-spill-XXXXXX").string();
        fd = ::mkstemp(name.data());
        if (fd >= 0) ::unlink(name.c_str());
    }
    if (fd < 0)
        return makeError("{}: cannot create a temporary file for {}: {}", folder.string(), what,
                         std::strerror(errno));
    return SpillFile(fd, folder, std::move(what));
}

SpillFile::SpillFile(int fd, fs::path folder, std::string what)
    : m_fd(fd), m_folder(std::move(folder)), m_what(std::move(what)) {}

SpillFile::SpillFile(SpillFile&& other) noexcept
    : m_fd(std::exchange(other.m_fd, -1)),
      m_folder(std::move(other.m_folder)),
      m_what(std::move(other.m_what)),
      m_buffer(std::move(other.m_buffer)),
      m_written(other.m_written),
      m_size(other.m_size) {}

SpillFile& SpillFile::operator=(SpillFile&& other) noexcept {
    if (this != &other) {
        if (m_fd >= 0) ::close(m_fd);
        m_fd = std::exchange(other.m_fd, -1);
        m_folder = std::move(other.m_folder);
        m_what = std::move(other.m_what);
        m_buffer = std::move(other.m_buffer);
        m_written = other.m_written;
        m_size = other.m_size;
    }
    return *this;
}

SpillFile::~SpillFile() {
    if (m_fd >= 0) ::close(m_fd);
}

Error SpillFile::ioError(std::string_view action) const {
    return makeError("{}: cannot {} the temporary file of {}: {}", m_folder.string(), action,
                     m_what, errno ? std::strerror(errno) : "truncated");
}

Status SpillFile::append(std::span<const std::byte> bytes) {
    if (m_buffer.size() + bytes.size() > kBufferBytes) TESSERA_CHECK(flush());
    if (bytes.size() >= kBufferBytes) {
        TESSERA_CHECK(writeAt(m_written, bytes));
        m_written += bytes.size();
    } else {
        m_buffer.insert(m_buffer.end(), bytes.begin(), bytes.end());
    }
    m_size += bytes.size();
    return {};
}

Status SpillFile::flush() {
    if (m_buffer.empty()) return {};
    TESSERA_CHECK(writeAt(m_written, m_buffer));
    m_written += m_buffer.size();
    m_buffer.clear();
    return {};
}

Status SpillFile::writeAt(uint64_t offset, std::span<const std::byte> bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        errno = 0;
        const ssize_t n = ::pwrite(m_fd, bytes.data() + done, bytes.size() - done,
                                   static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return ioError("write");
        done += static_cast<size_t>(n);
    }
    return {};
}

Status SpillFile::readAt(uint64_t offset, std::span<std::byte> bytes) {
    TESSERA_CHECK(flush());
    size_t done = 0;
    while (done < bytes.size()) {
        errno = 0;
        const ssize_t n = ::pread(m_fd, bytes.data() + done, bytes.size() - done,
                                  static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return ioError("read back");
        done += static_cast<size_t>(n);
    }
    return {};
}

}  // namespace tessera::colmap
