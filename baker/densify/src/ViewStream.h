#pragma once
// The streaming densify (Densify.cpp drives it): views are fused in index order, a few at a
// time; a block's filtered maps, the raw maps they are filtered from and the images those
// are swept from are computed (in parallel) when the block first needs them, and each is
// dropped as soon as no later view reads it (DensifySchedule.h), or earlier, needed last
// first, when the view data would exceed the memory budget (computed again when needed, with
// the same result). The points are those of fusing every map held at once, byte for byte,
// whatever the budget and the thread count.

#include <cstdint>
#include <optional>
#include <vector>

#include "densify/DensifySchedule.h"
#include "densify/DepthAccuracy.h"
#include "densify/Fusion.h"
#include "import/CaptureImport.h"
#include "tessera/core/Result.h"

namespace tessera::densify {

struct DensifyOptions;

struct StreamReport {
    uint64_t peakBytes = 0;          // view data resident at once: images, maps, fusion masks
    uint64_t peakDepthMapBytes = 0;  // of which depth maps (raw and filtered, with their scores)
    uint64_t largestViewBytes = 0;   // one view's image, raw and filtered maps and mask
    size_t sweeps = 0;               // raw maps swept (or read back, for --fuse)
    size_t recomputed = 0;           // raw or filtered maps computed again after a drop
    size_t imageLoads = 0;
    double sweepSeconds = 0;         // in the sweeps (or reads) of the raw maps
};

class ViewStream {
public:
    // views: prepared (cameras, depth ranges, neighbours), images not loaded; capture: where
    // they are loaded from. fromFiles: raw maps are read from CAPTURE/dense/depth/ (--fuse).
    ViewStream(const baker::Capture& capture, std::vector<StereoView>& views, const DensifyOptions& options,
               uint64_t budget, size_t blockViews, bool fromFiles);

    // Fuses every view, in index order. Tallies the maps against the ground truth when the
    // capture has one (gt/depth). The points go to `sink` as they are fused.
    Status fuseAll(FusionSink& sink);
    // A shard: sweeps the views of `todo` (keeping a map already on disk with the right key)
    // and writes them to CAPTURE/dense/depth/. Returns how many were kept.
    Result<size_t> sweepShard(const std::vector<size_t>& todo);

    std::optional<DepthAccuracy> rawAccuracy() { return m_rawTally ? m_rawTally->result() : std::nullopt; }
    std::optional<DepthAccuracy> filteredAccuracy() {
        return m_filteredTally ? m_filteredTally->result() : std::nullopt;
    }
    const StreamReport& report() const { return m_report; }

private:
    Status loadImages(const std::vector<size_t>& views, bool keepColour);
    uint64_t depthMapKey(size_t v) const;
    Status computeRaw(const std::vector<size_t>& views);
    Status computeFiltered(const std::vector<size_t>& views);
    // After `views`' maps (raw or filtered) are computed: a view computed before counts as a
    // recomputation; the first time, its map is marked done and tallied against the ground truth.
    Status noteComputed(const std::vector<size_t>& views, const std::vector<DepthMap>& maps,
                        std::vector<char>& done, std::optional<AccuracyTally>& tally);
    bool filteredNeeded(size_t u) const;
    bool rawNeeded(size_t w) const;
    bool greyNeeded(size_t w) const;
    void dropUnneeded();
    // Drops data none of `keep` is, needed last first, while the resident bytes plus
    // `incoming` exceed the budget.
    void makeRoom(const std::vector<char>& keep, uint64_t incoming);
    uint64_t residentBytes(uint64_t* depthMaps = nullptr) const;
    void notePeak();
    uint64_t pixels(size_t v) const;

    const baker::Capture& m_capture;
    std::vector<StereoView>& m_views;
    const DensifyOptions& m_options;
    DensifySchedule m_schedule;
    uint64_t m_budget;
    size_t m_blockViews;
    bool m_fromFiles;
    uint64_t m_optionsSeed = 0;
    std::vector<std::optional<uint64_t>> m_ownKey;  // per view, from its grey image
    std::vector<DepthMap> m_raw, m_filtered;        // empty when not resident
    std::vector<cv::Mat> m_used;                    // fusion masks, of views not fused yet
    std::vector<char> m_rawDone, m_filteredDone;    // computed once already (tallied)
    size_t m_next = 0;                              // the first view not fused yet
    std::optional<AccuracyTally> m_rawTally, m_filteredTally;
    StreamReport m_report;
};

}  // namespace tessera::densify
