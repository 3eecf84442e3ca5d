#include "tessera/core/FileIO.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace tessera {
namespace fs = std::filesystem;

namespace {

Error ioError(const fs::path& path, std::string_view what) {
    return makeError("{}: {}: {}", path.string(), what, std::strerror(errno));
}

// A unique sibling name, so the rename is within one file system (atomic).
fs::path tempSibling(const fs::path& path) {
    static std::atomic<unsigned> counter{0};
    return fs::path(path.string() + fmt::format(".tmp-{}-{}", ::getpid(), counter++));
}

}  // namespace

Result<std::vector<std::byte>> readFile(const fs::path& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return ioError(path, "cannot open");
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        ::close(fd);
        return ioError(path, "cannot stat");
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return makeError("{}: not a regular file", path.string());
    }
    std::vector<std::byte> bytes(static_cast<size_t>(st.st_size));
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ::close(fd);
            return ioError(path, "read failed");
        }
        done += static_cast<size_t>(n);
    }
    ::close(fd);
    return bytes;
}

Result<std::string> readTextFile(const fs::path& path) {
    TESSERA_TRY(auto bytes, readFile(path));
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

Status writeFileAtomic(const fs::path& path, std::span<const std::byte> bytes) {
    TESSERA_TRY(auto file, AtomicFile::create(path));
    TESSERA_CHECK(file.write(bytes));
    return file.commit();
}

Status writeTextFileAtomic(const fs::path& path, std::string_view text) {
    return writeFileAtomic(path, std::as_bytes(std::span(text.data(), text.size())));
}

// ---- Output checks ----

namespace {

// The folder a file path lives in ("." for a bare name).
fs::path folderOf(const fs::path& path) {
    const fs::path parent = path.parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

Status checkWritableFolder(const fs::path& folder, const fs::path& forPath, std::string_view option) {
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0)
        return makeError("{} {}: the folder {} does not exist", option, forPath.string(),
                         folder.string());
    if (!S_ISDIR(st.st_mode))
        return makeError("{} {}: {} is not a folder", option, forPath.string(), folder.string());
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        return makeError("{} {}: the folder {} is not writable", option, forPath.string(),
                         folder.string());
    return {};
}

// Refuses to replace anything but a regular file (a rename over a device node as root would
// replace the node itself).
Status checkReplaceable(const fs::path& path, std::string_view option) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};  // nothing there yet
    if (S_ISDIR(st.st_mode))
        return makeError("{} {}: is a folder, not a file", option, path.string());
    if (!S_ISREG(st.st_mode))
        return makeError("{} {}: is a device, pipe or socket, not a regular file; refusing to "
                         "replace it",
                         option, path.string());
    return {};
}

}  // namespace

Status checkOutputFile(const fs::path& path, std::string_view option) {
    if (path.empty()) return makeError("{}: empty output path", option);
    TESSERA_CHECK(checkReplaceable(path, option));
    return checkWritableFolder(folderOf(path), path, option);
}

Status checkOutputDirectory(const fs::path& path, std::string_view option) {
    if (path.empty()) return makeError("{}: empty output path", option);
    std::error_code ec;
    if (fs::exists(path, ec)) {
        if (!fs::is_directory(path, ec))
            return makeError("{} {}: exists and is not a folder", option, path.string());
        return checkWritableFolder(path, path, option);
    }
    // Created later: the nearest existing ancestor must let us.
    fs::path ancestor = fs::absolute(path, ec).parent_path();
    while (!ancestor.empty() && !fs::exists(ancestor, ec) && ancestor != ancestor.root_path())
        ancestor = ancestor.parent_path();
    return checkWritableFolder(ancestor.empty() ? fs::path(".") : ancestor, path, option);
}

// ---- AtomicFile ----

AtomicFile::AtomicFile(fs::path path, fs::path tempPath, int fd, bool unnamed)
    : m_path(std::move(path)), m_tempPath(std::move(tempPath)), m_fd(fd), m_unnamed(unnamed) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : m_path(std::move(other.m_path)), m_tempPath(std::move(other.m_tempPath)),
      m_fd(std::exchange(other.m_fd, -1)), m_unnamed(other.m_unnamed) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
    if (this != &other) {
        discard();
        m_path = std::move(other.m_path);
        m_tempPath = std::move(other.m_tempPath);
        m_fd = std::exchange(other.m_fd, -1);
        m_unnamed = other.m_unnamed;
    }
    return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
    if (m_fd >= 0) {
        ::close(m_fd);
        m_fd = -1;
        if (!m_unnamed) {
            std::error_code ignored;
            fs::remove(m_tempPath, ignored);
        }
    }
}

Result<AtomicFile> AtomicFile::create(const fs::path& path) {
    TESSERA_CHECK(checkReplaceable(path, "output"));
    fs::path temp = tempSibling(path);
    // An unnamed file in the output's folder: the kernel frees it if we die before commit().
    int fd = ::open(folderOf(path).c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0644);
    if (fd >= 0) return AtomicFile(path, temp, fd, true);
    // File systems without O_TMPFILE: a named sibling.
    fd = ::open(temp.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) return ioError(path, "cannot create");
    return AtomicFile(path, temp, fd, false);
}

Status AtomicFile::write(std::span<const std::byte> bytes) {
    assert(m_fd >= 0);
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(m_fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return ioError(m_path, "write failed");
        done += static_cast<size_t>(n);
    }
    return {};
}

Status AtomicFile::writeAt(uint64_t offset, std::span<const std::byte> bytes) {
    assert(m_fd >= 0);
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::pwrite(m_fd, bytes.data() + done, bytes.size() - done,
                             static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return ioError(m_path, "write failed");
        done += static_cast<size_t>(n);
    }
    return {};
}

Status AtomicFile::commit() {
    assert(m_fd >= 0);
    if (::fsync(m_fd) != 0) {
        Error e = ioError(m_path, "fsync failed");
        discard();
        return e;
    }
    // Checked again at the end: the path may have become a folder or a device meanwhile.
    if (Status replaceable = checkReplaceable(m_path, "output"); !replaceable) {
        discard();
        return replaceable.error();
    }
    if (m_unnamed) {
        // Give the unnamed file its temporary name, then rename it over the output (linkat
        // cannot replace an existing file).
        const std::string self = fmt::format("/proc/self/fd/{}", m_fd);
        if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, m_tempPath.c_str(), AT_SYMLINK_FOLLOW) != 0) {
            Error e = ioError(m_path, "cannot link the temporary file into its folder");
            discard();
            return e;
        }
        m_unnamed = false;  // from here on there is a name to remove on failure
    }
    ::close(m_fd);
    m_fd = -1;
    if (::rename(m_tempPath.c_str(), m_path.c_str()) != 0) {
        Error e = ioError(m_path, "cannot rename temporary file into place");
        std::error_code ignored;
        fs::remove(m_tempPath, ignored);
        return e;
    }
    return {};
}

// ---- MappedFile ----

MappedFile::MappedFile(MappedFile&& other) noexcept
    : m_path(std::move(other.m_path)), m_data(std::exchange(other.m_data, nullptr)),
      m_size(std::exchange(other.m_size, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
    if (this != &other) {
        release();
        m_path = std::move(other.m_path);
        m_data = std::exchange(other.m_data, nullptr);
        m_size = std::exchange(other.m_size, 0);
    }
    return *this;
}

MappedFile::~MappedFile() { release(); }

void MappedFile::dropPages() const {
    if (m_data != nullptr && m_size > 0)
        ::madvise(const_cast<std::byte*>(m_data), m_size, MADV_DONTNEED);  // advice: no error to handle
}

void MappedFile::release() {
    if (m_data != nullptr && m_size > 0)
        ::munmap(const_cast<std::byte*>(m_data), m_size);
    m_data = nullptr;
    m_size = 0;
}

Result<MappedFile> MappedFile::open(const fs::path& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return ioError(path, "cannot open");
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        ::close(fd);
        return ioError(path, "cannot stat");
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return makeError("{}: not a regular file", path.string());
    }
    MappedFile file;
    file.m_path = path;
    file.m_size = static_cast<size_t>(st.st_size);
    if (file.m_size > 0) {
        void* data = ::mmap(nullptr, file.m_size, PROT_READ, MAP_PRIVATE, fd, 0);
        if (data == MAP_FAILED) {
            ::close(fd);
            file.m_size = 0;
            return ioError(path, "cannot map");
        }
        file.m_data = static_cast<const std::byte*>(data);
    }
    ::close(fd);
    return file;
}

}  // namespace tessera
