#pragma once
// Accuracy of depth maps against a synthetic capture's ground truth (gt/depth/<image>.tiff,
// camera-z metres, sky = 0): median relative depth error over the pixels given a depth, and
// completeness, the share of surface (non-sky) pixels given one. The median is to 1e-5
// (ErrorHistogram).

#include <filesystem>
#include <optional>
#include <vector>

#include "densify/DepthMap.h"
#include "densify/ErrorHistogram.h"
#include "tessera/core/Result.h"

namespace tessera::densify {

struct DepthAccuracy {
    double medianRelativeError = 0;
    double within1Percent = 0;  // share of estimated pixels with relative error below 1 %
    double completeness = 0;
    size_t estimatedPixels = 0;
    size_t surfacePixels = 0;
};

// Compares one map with a ground-truth depth image (resized to the map by nearest sampling).
DepthAccuracy compareDepth(const cv::Mat& estimate, const cv::Mat& truth);

// The tally of relative depth errors: the median from a histogram (bins of 1e-5 up to 1),
// the share within 1 % counted exactly.
struct DepthTally {
    ErrorHistogram errors{1e-5, 1.0};
    size_t within1Percent = 0;
    size_t surface = 0;
};

// The same over views given one at a time, in any order (a streaming densify drops each map
// after adding it): what it keeps is a histogram, whatever the number of views.
class AccuracyTally {
public:
    explicit AccuracyTally(std::filesystem::path gtDepthDir) : m_dir(std::move(gtDepthDir)) {}
    // Adds views[v]'s map if its ground truth exists; errors name a ground truth that is not
    // a float depth image.
    Status add(const StereoView& view, const cv::Mat& depth);
    // nullopt when no view added had a ground truth.
    std::optional<DepthAccuracy> result() const;

private:
    std::filesystem::path m_dir;
    DepthTally m_tally;
    bool m_any = false;
};

// Over every view whose ground truth exists in `gtDepthDir`; nullopt when none does.
Result<std::optional<DepthAccuracy>> compareWithGroundTruth(
    const std::filesystem::path& gtDepthDir, const std::vector<StereoView>& views,
    const std::vector<DepthMap>& maps);

}  // namespace tessera::densify
