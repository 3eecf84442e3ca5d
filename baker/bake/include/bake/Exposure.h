#pragma once
// Each view's exposure relative to the capture's: per RGB channel, the factor by which its
// photo is brighter than the consensus of the photos that see the same surface points (its
// auto-exposure, white balance and veiling glare, to first order a gain). The runtime's
// blend compares views' colours after dividing this out (ibr::blendAgreement), so that two
// views that see the same surface under different exposures are not taken for views that
// disagree about it (docs/baking.md).
//
// Estimated from the structure-from-motion tracks (well spread, verified points; the dense
// points add many more samples of the same surfaces and nothing else): a track's colour in a
// view is its photo's 5x5 mean at the observation. Medians throughout, so that occlusions,
// specular highlights and misregistered tracks do not move it.
//
// Bounded memory: the estimate keeps at most ExposureOptions::maxSamples track colours of the
// whole capture, whatever its number of views (ExposureSamples). A view's gain is a median
// over its tracks, which a few thousand of them fix as well as a hundred thousand do.

#include <array>
#include <cstdint>
#include <mutex>
#include <vector>

#include <opencv2/core.hpp>

#include "import/CaptureImport.h"
#include "tessera/core/Result.h"

namespace tessera::baker {

using Exposure = std::array<float, 3>;  // R, G, B

struct TrackColour {
    std::uint64_t pointId = 0;
    std::array<float, 3> rgb{};  // R, G, B in [0, 255]
};

struct ExposureOptions {
    // A view with fewer tracks that other views also see keeps exposure 1: too few to say.
    int minTracks = 30;
    // Rounds of the estimate: each compares the views' colours with the consensus of the
    // others, corrected by their exposure of the round before.
    int rounds = 4;
    // Exposures are kept within [1 / maxRatio, maxRatio]: photos further apart than this
    // are not a gain apart.
    float maxRatio = 4.0f;
    // At most this many track colours of the whole capture are held (24 bytes each while
    // sampled, 40 while solved): above it, the points kept are a hash-chosen half, quarter,
    // ... of all (ExposureSamples), the same in every view so that tracks stay whole.
    size_t maxSamples = size_t{1} << 22;
};

// The colours of a view's SfM track observations (PointObservation::views == 0) in its
// photo (CV_8UC3 BGR): the 5x5 mean at each, where it lies inside the photo and no channel
// of the mean is near black or saturated (a clipped colour says nothing of the gain).
std::vector<TrackColour> sampleTrackColours(const cv::Mat& bgr, const std::vector<PointObservation>& observations);

// Per view (of `colours`, each view's tracks, any order): its exposure. For every view and
// channel, the median over its tracks seen by at least two other views of log(its colour)
// - log(median of the others' colours, each divided by its exposure); repeated
// ExposureOptions::rounds times, then scaled so that the median view's exposure is 1 per
// channel. Deterministic.
std::vector<Exposure> solveExposure(const std::vector<std::vector<TrackColour>>& colours,
                                    const ExposureOptions& options = {});

// The track colours of a capture's views, thinned to at most `maxSamples`: a point is kept
// when the top `level()` bits of a hash of its id are zero, `level()` the smallest for which
// the kept colours of every view added fit. That level depends only on what was added, not
// on the order (each time the kept colours overflow, the level rises by one, which a level
// below the final one always does), so the estimate is deterministic whatever the threads;
// below `maxSamples` nothing is thinned and the estimate is exactly that of every track.
// add() may be called from several threads.
class ExposureSamples {
public:
    explicit ExposureSamples(size_t maxSamples);
    void add(uint32_t view, const std::vector<TrackColour>& colours);
    int level() const { return level_; }
    size_t size() const { return entries_.size(); }
    // The exposures of views [0, views), by solveExposure's rule; consumes the samples.
    std::vector<Exposure> solve(size_t views, const ExposureOptions& options = {}) &&;

    struct Entry {
        std::uint64_t pointId;
        uint32_t view;
        std::array<float, 3> logRgb;
    };

private:
    bool kept(std::uint64_t pointId) const;
    void raiseLevel();

    size_t maxSamples_;
    int level_ = 0;
    std::vector<Entry> entries_;
    std::mutex mutex_;
};

// Every view's exposure: loads each photo and its observations (in parallel, with a
// progress bar), samples them into ExposureSamples and solves. Errors name the photo.
Result<std::vector<Exposure>> estimateExposure(const Capture& capture, const ExposureOptions& options = {});

}  // namespace tessera::baker
