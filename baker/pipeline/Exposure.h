#pragma once
// Each view's exposure relative to the capture's: per RGB channel, the factor by which its
// photo is brighter than the consensus of the photos that see the same surface points (its
// auto-exposure, white balance and veiling glare, to first order a gain). The runtime's
// blend compares views' colours after dividing this out (ibr::blendAgreement), so that two
// views that see the same surface under different exposures are not taken for views that
// disagree about it (README "Exposure").
//
// Estimated from the structure-from-motion tracks (well spread, verified points; the dense
// points add many more samples of the same surfaces and nothing else): a track's colour in a
// view is its photo's 5x5 mean at the observation. Medians throughout, so that occlusions,
// specular highlights and misregistered tracks do not move it.

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/CaptureImport.h"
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

// Every view's exposure: loads each photo and its observations (in parallel, with a
// progress bar), samples them and solves. Errors name the photo.
Result<std::vector<Exposure>> estimateExposure(const Capture& capture, const ExposureOptions& options = {});

}  // namespace tessera::baker
