#pragma once
// PackageStream: writes a package to disk chunk by chunk, in layout order, as the chunks are
// produced, so that neither a bake nor a merge holds the whole package in memory. The file
// is byte for byte what PackageWriter::serialize() gives for the same chunks (the same
// alignment, zero padding, TOC and header). The TOC sits at offset 64, before the chunks, so
// the chunk count is given up front; the TOC and the header are written last. The output is
// an AtomicFile: nothing appears at the path unless finish() succeeds.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "tessera/core/FileIO.h"
#include "tessera/core/Result.h"
#include "tessera/format/PackageWriter.h"

namespace tessera::format {

class PackageStream {
public:
    static Result<PackageStream> create(const std::filesystem::path& path, uint32_t chunkCount,
                                        uint32_t viewCount);

    // The next chunk in file order (metadata, each view's chunks in view order, scene-level
    // statistics): its offset and content hash are set here, its bytes written at once.
    Status append(const EncodedChunk& chunk);

    // Writes the TOC and the header and commits; an error unless exactly chunkCount chunks
    // were appended. Returns the file size.
    Result<uint64_t> finish();

    uint64_t bytesWritten() const { return m_cursor; }

private:
    PackageStream(AtomicFile file, uint32_t chunkCount, uint32_t viewCount);

    AtomicFile m_file;
    uint32_t m_chunkCount = 0;
    uint32_t m_viewCount = 0;
    uint64_t m_cursor = 0;  // end of what has been written
    std::vector<TocEntry> m_toc;
};

}  // namespace tessera::format
