#pragma once
// `tessera-bake merge`: the shard packages of one sharded bake (Shard.h) joined into the
// package the single-process bake of the same capture and options writes, byte for byte.
// Each view's chunks are copied as stored (never decoded and encoded again); the metadata
// is the shards' own without their shard record, the label statistics theirs re-indexed.
// Streamed to the output's temporary file view by view: memory does not grow with the bake.
//
// Refused, with an error naming the file, before anything is written: a part that is not a
// shard package or is corrupt (every byte verified), shards of different captures, options
// or shard counts, a missing or duplicate shard, views missing or held twice.

#include <cstdint>
#include <filesystem>
#include <span>

#include "tessera/core/Result.h"

namespace tessera::baker {

struct MergeReport {
    size_t shards = 0;
    size_t views = 0;
    uint64_t packageBytes = 0;
    double seconds = 0;
};

Result<MergeReport> mergeShards(std::span<const std::filesystem::path> parts,
                                const std::filesystem::path& out);

}  // namespace tessera::baker
