#pragma once
// Saving edited labels as a new package. The LABELS chunks (one byte per superpixel) and
// the LABEL_STATISTICS chunk (per-view counts) keep their sizes whatever the labels are, so
// the new file is the open file's bytes with those chunks overwritten in place and their
// content hashes, the TOC hash and the header hash updated: every other byte (metadata,
// images, label maps, superpixels, depth samples, meshes, likelihood terms, offsets) is
// copied as it is. The result is re-read and its labels decoded before it is committed.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/format/PackageReader.h"

namespace tessera::editor {

// Superpixels per label, per view, as LABEL_STATISTICS stores them.
format::LabelStatistics countLabels(const std::vector<std::vector<uint8_t>>& labels);

// The bytes of `reader`'s package with `labels` (one vector per view, each the size of the
// view's LABELS chunk) and matching statistics. Errors if the package has a view without
// a LABELS chunk, a size mismatches or a label is out of range.
Result<std::vector<std::byte>> packageWithLabels(const format::PackageReader& reader,
                                                 const std::vector<std::vector<uint8_t>>& labels);

struct SaveOptions {
    // Writing over the package `reader` has open needs the user's confirmation.
    bool overwriteOpenFile = false;
};

// packageWithLabels() written atomically to `out` (temp file, fsync, rename): on any error
// nothing at `out` changes. Refuses `out` == the open file unless options allow it.
Status saveWithLabels(const format::PackageReader& reader, const std::filesystem::path& openPath,
                      const std::vector<std::vector<uint8_t>>& labels,
                      const std::filesystem::path& out, const SaveOptions& options = {});

}  // namespace tessera::editor
