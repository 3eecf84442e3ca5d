#include "densify/DepthAccuracy.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace tessera::densify {

namespace {

void tally(const cv::Mat& estimate, const cv::Mat& truth, DepthTally& t) {
    cv::Mat gt;
    cv::resize(truth, gt, estimate.size(), 0, 0, cv::INTER_NEAREST);
    for (int y = 0; y < gt.rows; ++y)
        for (int x = 0; x < gt.cols; ++x) {
            const float g = gt.at<float>(y, x);
            if (!(g > 0)) continue;
            ++t.surface;
            const float d = estimate.at<float>(y, x);
            if (d > 0) {
                const float e = std::abs(d - g) / g;
                t.errors.add(e);
                if (e < 0.01f) ++t.within1Percent;
            }
        }
}

DepthAccuracy summarise(const DepthTally& t) {
    DepthAccuracy a;
    a.surfacePixels = t.surface;
    a.estimatedPixels = t.errors.count();
    if (t.errors.count() > 0) {
        a.within1Percent = static_cast<double>(t.within1Percent) / static_cast<double>(t.errors.count());
        a.medianRelativeError = t.errors.median();
    }
    if (t.surface) a.completeness = static_cast<double>(t.errors.count()) / static_cast<double>(t.surface);
    return a;
}

}  // namespace

DepthAccuracy compareDepth(const cv::Mat& estimate, const cv::Mat& truth) {
    DepthTally t;
    tally(estimate, truth, t);
    return summarise(t);
}

Status AccuracyTally::add(const StereoView& view, const cv::Mat& depth) {
    const std::filesystem::path file = m_dir / (std::filesystem::path(view.name).stem().string() + ".tiff");
    if (!std::filesystem::exists(file)) return {};
    const cv::Mat truth = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (truth.empty() || truth.type() != CV_32FC1) return makeError("{}: not a 32-bit float depth image", file.string());
    tally(depth, truth, m_tally);
    m_any = true;
    return {};
}

std::optional<DepthAccuracy> AccuracyTally::result() const {
    if (!m_any) return std::nullopt;
    return summarise(m_tally);
}

Result<std::optional<DepthAccuracy>> compareWithGroundTruth(const std::filesystem::path& gtDepthDir,
                                                            const std::vector<StereoView>& views,
                                                            const std::vector<DepthMap>& maps) {
    AccuracyTally tally(gtDepthDir);
    for (size_t v = 0; v < views.size(); ++v) TESSERA_CHECK(tally.add(views[v], maps[v].depth));
    return tally.result();
}

}  // namespace tessera::densify
