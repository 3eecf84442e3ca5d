#pragma once
// A temporary file for data too large to hold while a writer makes its output: unnamed
// (O_TMPFILE, or created and unlinked at once where the file system lacks it), so that
// nothing is left behind however the process ends, and closed (its space freed) when the
// object goes. Appends are buffered; reads are positional and see everything appended.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::colmap {

class SpillFile {
public:
    // In `folder` (the output's, so that it takes the output's disk, not $TMPDIR's); `what`
    // names the data in errors ("the observations of sparse/images.txt").
    static Result<SpillFile> create(const std::filesystem::path& folder, std::string what);
    SpillFile(SpillFile&& other) noexcept;
    SpillFile& operator=(SpillFile&& other) noexcept;
    SpillFile(const SpillFile&) = delete;
    SpillFile& operator=(const SpillFile&) = delete;
    ~SpillFile();

    Status append(std::span<const std::byte> bytes);
    Status append(std::string_view text) { return append(std::as_bytes(std::span(text))); }
    // Writes at an offset, past the buffer (for a file filled out of order: no appends).
    Status writeAt(uint64_t offset, std::span<const std::byte> bytes);
    // Reads size bytes at offset (flushing the appends first); a short file is an error.
    Status readAt(uint64_t offset, std::span<std::byte> bytes);
    uint64_t size() const { return m_size; }

private:
    SpillFile(int fd, std::filesystem::path folder, std::string what);
    Status flush();
    Error ioError(std::string_view action) const;

    int m_fd = -1;
    std::filesystem::path m_folder;
    std::string m_what;
    std::vector<std::byte> m_buffer;  // appends not yet written
    uint64_t m_written = 0;           // bytes in the file
    uint64_t m_size = 0;              // bytes in the file and the buffer
};

}  // namespace tessera::colmap
