#pragma once
// Writes fused points as the baker reads them (pipeline/DensePoints.h): a binary
// little-endian PLY (x, y, z float; red, green, blue uchar) and `<ply>.vis` beside it.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "densify/Fusion.h"
#include "tessera/core/ByteWriter.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Result.h"

namespace tessera::densify {

// Streams points to temporaries as they are added, a megabyte at a time, so that a cloud
// need not fit in memory: the visibility straight into its temporary (its count, first in
// the file, written at the end), the PLY's vertices into a scratch file that is copied
// behind the header (whose vertex count is known only at the end). finish() renames both
// into place, the visibility first: an interrupted run never leaves a PLY whose visibility
// file belongs to another cloud without the reader noticing (counts). A file whose bytes
// would not change is left untouched (its modification time too): the sharded chain's later
// steps tell from those times what is still up to date. Without finish(), nothing is left.
class DenseCloudWriter {
public:
    static Result<DenseCloudWriter> create(const std::filesystem::path& ply);

    // A write error is kept and returned by finish(); later points are then dropped.
    void add(const FusedPoint& point);
    Status finish();
    uint64_t points() const { return m_points; }

private:
    DenseCloudWriter(std::filesystem::path ply, AtomicFile vis, AtomicFile vertices);
    void flush(bool force);

    std::filesystem::path m_ply;
    AtomicFile m_vis, m_vertices;
    ByteWriter m_visBuffer, m_vertexBuffer;
    uint64_t m_points = 0, m_visBytes = 0, m_vertexBytes = 0;
    Status m_status;
};

// The whole cloud at once, through DenseCloudWriter.
Status writeDenseCloud(const std::filesystem::path& ply, const std::vector<FusedPoint>& points);

}  // namespace tessera::densify
