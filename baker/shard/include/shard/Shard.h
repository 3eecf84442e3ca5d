#pragma once
// Sharded bakes: `bake --shard I/N` bakes shard I of N (0-based, as SLURM_ARRAY_TASK_ID and
// Kubernetes' JOB_COMPLETION_INDEX count) into a shard package, and `merge` joins the N
// shard packages into the package a single bake writes, byte for byte.
//
// The partition is the capture's views along a space-filling curve of their camera centres
// (SpatialOrder.h) cut into N blocks, so every task computes it alone from the capture. A
// shard computes the superpixels and geometry of its views and of the views they are scored
// against (computed, not stored), and stores only its own views.
//
// A shard package is a valid .tpk of the same format holding the shard's views (local view
// indices 0..m-1, in global order), a LABEL_STATISTICS chunk for them, and the metadata the
// full bake writes plus a "shard" record (see ShardRecord). One difference: a view's
// LIKELIHOOD_TERMS name target views by their index in the whole bake, which a package of m
// views would reject, so a shard stores that chunk, byte for byte, under the optional type
// kShardLikelihoodTermsType (readers skip it; its content hash is still checked) and merge
// gives it back its type.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "import/CaptureImport.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

// An optional chunk type of shard packages only: LIKELIHOOD_TERMS whose target views are
// indices into the whole bake.
inline constexpr uint32_t kShardLikelihoodTermsType = 1009;

struct ShardSpec {
    uint32_t index = 0;  // 0-based
    uint32_t count = 1;
};

// "I/N" with 0 <= I < N.
Result<ShardSpec> parseShardSpec(const std::string& text);

// What merge checks a shard against the others with, stored in the metadata as "shard".
struct ShardRecord {
    ShardSpec spec;
    uint64_t viewCount = 0;           // views of the whole bake
    std::vector<uint64_t> views;      // this shard's views, their indices in the whole bake
    std::string captureFingerprint;   // 16 hex digits
    std::string optionsHash;          // 16 hex digits

    nlohmann::json toJson() const;
    // Errors name `where` (the shard file) and what is missing or malformed.
    static Result<ShardRecord> fromJson(const nlohmann::json& json, const std::string& where);
};

// A hash of what the bake reads from the capture: every baked and held-out view's name,
// camera and point observations, and the size of each baked photo. Equal for two copies
// of a capture, different when its model, dense points or photo set differ.
Result<uint64_t> captureFingerprint(const Capture& capture);

std::string hex64(uint64_t value);

}  // namespace tessera::baker
