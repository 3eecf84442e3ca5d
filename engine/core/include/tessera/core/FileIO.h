#pragma once
// File I/O with the project's guarantees: reads that name the file in their errors, and
// atomic writes (temp file in the same folder, fsync, rename) so that a crash or an error
// never leaves a half-written output behind.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera {

// Reads a whole file. Errors name the file.
Result<std::vector<std::byte>> readFile(const std::filesystem::path& path);
Result<std::string> readTextFile(const std::filesystem::path& path);

// Writes bytes atomically: path.tmp-XXXX, fsync, rename over path.
Status writeFileAtomic(const std::filesystem::path& path, std::span<const std::byte> bytes);
Status writeTextFileAtomic(const std::filesystem::path& path, std::string_view text);

// Checks, before any work, that `path` can be written as an output file: not a directory,
// not a device, pipe or socket (an existing regular file is replaced), in an existing,
// writable folder. `option` names the flag in the error ("--out"). Commands call this first,
// so that a bad output path fails in a second, not after an hour of baking.
Status checkOutputFile(const std::filesystem::path& path, std::string_view option);
// The same for an output folder: an existing folder, or one that can be created (its
// nearest existing ancestor is a writable folder).
Status checkOutputDirectory(const std::filesystem::path& path, std::string_view option);

// A temporary output that becomes `path` only on commit(); otherwise it is removed when
// destroyed. For outputs written piece by piece (e.g. a package streamed to disk). The
// temporary is an unnamed file (O_TMPFILE) where the file system supports it, so that a
// process killed mid-write (even by SIGKILL) leaves nothing behind; it gets a name only
// for the instant between link and rename in commit(). Elsewhere it is a hidden sibling
// `path.tmp-PID-N`, removed on error and on destruction.
class AtomicFile {
public:
    static Result<AtomicFile> create(const std::filesystem::path& path);
    AtomicFile(AtomicFile&& other) noexcept;
    AtomicFile& operator=(AtomicFile&& other) noexcept;
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    Status write(std::span<const std::byte> bytes);
    // Writes at an offset, leaving the file position where it is (a streamed package's
    // header and table of contents, written last at the front of the file).
    Status writeAt(uint64_t offset, std::span<const std::byte> bytes);
    // fsync + rename over the final path.
    Status commit();
    // The open temporary, for a writer that needs a descriptor (another process writing
    // through /dev/fd/N of a dup(), or a writer reading back what it wrote: the file is
    // open for reading too); still owned by this object.
    int descriptor() const { return m_fd; }

private:
    AtomicFile(std::filesystem::path path, std::filesystem::path tempPath, int fd, bool unnamed);
    void discard();

    std::filesystem::path m_path;
    std::filesystem::path m_tempPath;  // where the temporary is (or, if unnamed, will be) linked
    int m_fd = -1;
    bool m_unnamed = false;  // O_TMPFILE: nothing on disk to remove until commit()
};

// A read-only memory mapping of a whole file (empty files map to an empty span).
class MappedFile {
public:
    static Result<MappedFile> open(const std::filesystem::path& path);
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    std::span<const std::byte> bytes() const { return {m_data, m_size}; }
    const std::filesystem::path& path() const { return m_path; }
    // Takes the pages read so far out of the process's resident set (MADV_DONTNEED): a
    // reader that walks a large file once keeps only what it reads next resident. The bytes
    // stay valid; pages touched again are read back from the file (the page cache).
    void dropPages() const;

private:
    MappedFile() = default;
    void release();

    std::filesystem::path m_path;
    const std::byte* m_data = nullptr;
    size_t m_size = 0;
};

}  // namespace tessera
