#include "shard/Merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "shard/Shard.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageStream.h"
#include "tessera/format/PackageVerify.h"

namespace tessera::baker {
namespace fs = std::filesystem;

namespace {

struct Part {
    fs::path path;
    format::PackageReader reader;
    ShardRecord record;
    nlohmann::json metadata;  // without the shard record: what the merged package holds
    std::vector<std::vector<size_t>> chunksOf;   // per local view, its TOC entries in order
    std::vector<std::optional<format::ViewLabelCounts>> counts;  // per local view
};

// Opens a part and checks every byte of it.
Result<Part> openPart(const fs::path& path) {
    TESSERA_TRY(auto reader, format::PackageReader::open(path));
    const format::VerifyReport verify = format::verifyPackage(reader);
    if (!verify.ok())
        return makeError("{}: corrupt shard ({} problem{}; `tessera-bake info --verify` lists them): {}",
                         path.string(), verify.problems.size(), verify.problems.size() == 1 ? "" : "s",
                         verify.problems.front());
    TESSERA_TRY(auto metadata, reader.metadata());
    TESSERA_TRY(ShardRecord record, ShardRecord::fromJson(metadata, path.string()));
    if (record.views.size() != reader.viewCount())
        return makeError("{}: holds {} views but its shard record lists {}", path.string(),
                         reader.viewCount(), record.views.size());
    metadata.erase("shard");
    Part part{path, std::move(reader), std::move(record), std::move(metadata), {}, {}};
    part.chunksOf.resize(part.reader.viewCount());
    part.counts.resize(part.reader.viewCount());
    const auto& entries = part.reader.entries();
    for (size_t i = 0; i < entries.size(); ++i)
        if (entries[i].view != format::kSceneLevel) part.chunksOf[entries[i].view].push_back(i);
    TESSERA_TRY(auto statistics, part.reader.labelStatistics());
    for (const auto& s : statistics) part.counts[s.view] = s;  // view < viewCount: checked by the decoder
    return part;
}

// Everything that must be equal across the parts of one bake.
Status checkSameBake(const Part& first, const Part& part) {
    const std::string a = first.path.string(), b = part.path.string();
    if (part.record.spec.count != first.record.spec.count)
        return makeError("{}: shard {} of {}, but {} is shard {} of {}: parts of different sharded bakes", b,
                         part.record.spec.index, part.record.spec.count, a, first.record.spec.index,
                         first.record.spec.count);
    if (part.record.captureFingerprint != first.record.captureFingerprint ||
        part.record.viewCount != first.record.viewCount)
        return makeError("{}: baked from a different capture than {} (capture fingerprint {} against {})", b, a,
                         part.record.captureFingerprint, first.record.captureFingerprint);
    if (part.record.optionsHash != first.record.optionsHash)
        return makeError("{}: baked with different options than {} (options hash {} against {})", b, a,
                         part.record.optionsHash, first.record.optionsHash);
    if (part.metadata != first.metadata)
        return makeError("{}: its metadata differs from {}'s (the same capture baked from another path or by "
                         "another version?)",
                         b, a);
    return {};
}

}  // namespace

Result<MergeReport> mergeShards(std::span<const fs::path> paths, const fs::path& out) {
    const auto start = std::chrono::steady_clock::now();
    if (paths.empty()) return makeError("merge: no shard packages given");
    // The output replaces its path only when it is complete, so an output that is one of the
    // inputs (the same file by device and inode, whatever the path says) would destroy a
    // shard that a rerun of the chain needs: refused before anything is written.
    for (const fs::path& path : paths) {
        std::error_code ec;
        if (fs::equivalent(out, path, ec))
            return makeError("{}: --out is the input shard {} (the same file); write the merged package elsewhere",
                             out.string(), path.string());
    }
    std::vector<Part> parts;
    {
        Progress progress("verify shards", paths.size(), "shards");
        for (const fs::path& path : paths) {
            TESSERA_TRY(Part part, openPart(path));
            parts.push_back(std::move(part));
            progress.advance();
        }
    }
    const Part& first = parts.front();
    const uint32_t count = first.record.spec.count;
    std::vector<const Part*> byIndex(count, nullptr);
    for (const Part& part : parts) {
        TESSERA_CHECK(checkSameBake(first, part));
        const Part*& slot = byIndex[part.record.spec.index];
        if (slot)
            return makeError("{}: shard {} of {} is given twice (also {})", part.path.string(),
                             part.record.spec.index, count, slot->path.string());
        slot = &part;
    }
    for (uint32_t i = 0; i < count; ++i)
        if (!byIndex[i])
            return makeError("merge: shard {} of {} is missing (given {} of them, from {})", i, count,
                             parts.size(), first.path.string());

    // Which part holds each view of the bake, at which local index.
    const uint64_t viewCount = first.record.viewCount;
    const nlohmann::json& names = first.metadata["views"];
    if (!names.is_array() || names.size() != viewCount)
        return makeError("{}: its metadata lists {} views, its shard record {}", first.path.string(),
                         names.is_array() ? names.size() : 0, viewCount);
    std::vector<std::optional<std::pair<const Part*, uint32_t>>> holder(viewCount);
    for (const Part* part : byIndex)
        for (uint32_t local = 0; local < part->record.views.size(); ++local) {
            const uint64_t g = part->record.views[local];
            if (holder[g])
                return makeError("{}: view {} ({}) is also in {}", part->path.string(), g,
                                 names[g].dump(), holder[g]->first->path.string());
            holder[g].emplace(part, local);
        }
    for (uint64_t g = 0; g < viewCount; ++g)
        if (!holder[g]) return makeError("merge: no shard holds view {} ({})", g, names[g].dump());

    // Streamed: metadata, each view's chunks as its shard stores them, the statistics.
    uint64_t chunkCount = 2;
    for (uint64_t g = 0; g < viewCount; ++g) chunkCount += holder[g]->first->chunksOf[holder[g]->second].size();
    if (chunkCount > format::kMaxChunks)
        return makeError("merge: {} chunks exceed a package's limit of {}", chunkCount, format::kMaxChunks);
    TESSERA_TRY(auto stream, format::PackageStream::create(out, static_cast<uint32_t>(chunkCount),
                                                           static_cast<uint32_t>(viewCount)));
    TESSERA_TRY(auto metadataChunk, format::encodeMetadataChunk(first.metadata));
    TESSERA_CHECK(stream.append(metadataChunk));
    format::LabelStatistics statistics;
    Progress progress("merge", viewCount, "views");
    for (uint64_t g = 0; g < viewCount; ++g) {
        const auto [part, local] = *holder[g];
        const format::PackageReader& reader = part->reader;
        TESSERA_TRY(auto camera, reader.camera(local));
        if (camera.name != names[g].get<std::string>())
            return makeError("{}: its view {} is {}, but view {} of the bake is {}", part->path.string(), local,
                             camera.name, g, names[g].dump());
        const auto& entries = reader.entries();
        for (size_t i : part->chunksOf[local]) {
            format::EncodedChunk chunk;
            chunk.entry = entries[i];
            chunk.entry.view = static_cast<uint32_t>(g);
            if (chunk.entry.type == kShardLikelihoodTermsType) {
                // Their target views, out of range in the shard, checked against the bake.
                if (auto terms = reader.likelihoodTermsAt(i, static_cast<uint32_t>(viewCount)); !terms)
                    return terms.error();
                chunk.entry.type = static_cast<uint32_t>(format::ChunkType::LikelihoodTerms);
                chunk.entry.flags = 0;
            } else if (!format::isKnownChunkType(chunk.entry.type)) {
                return makeError("{}: chunk {} has type {}, which a shard does not hold", part->path.string(), i,
                                 chunk.entry.type);
            }
            TESSERA_TRY(auto stored, reader.storedBytes(i));
            chunk.stored.assign(stored.begin(), stored.end());
            TESSERA_CHECK(stream.append(chunk));
        }
        if (!part->counts[local])
            return makeError("{}: no label statistics for its view {}", part->path.string(), local);
        format::ViewLabelCounts counts = *part->counts[local];
        counts.view = static_cast<uint32_t>(g);
        statistics.push_back(counts);
        progress.advance();
    }
    TESSERA_CHECK(stream.append(format::encodeLabelStatisticsChunk(statistics)));
    TESSERA_TRY(uint64_t size, stream.finish());

    MergeReport report;
    report.shards = parts.size();
    report.views = viewCount;
    report.packageBytes = size;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace tessera::baker
