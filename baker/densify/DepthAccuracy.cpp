#include "densify/DepthAccuracy.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace tessera::densify {

namespace {

struct Tally {
    std::vector<float> errors;
    size_t surface = 0;
};

void tally(const cv::Mat& estimate, const cv::Mat& truth, Tally& t) {
    cv::Mat gt;
    cv::resize(truth, gt, estimate.size(), 0, 0, cv::INTER_NEAREST);
    for (int y = 0; y < gt.rows; ++y)
        for (int x = 0; x < gt.cols; ++x) {
            const float g = gt.at<float>(y, x);
            if (!(g > 0)) continue;
            ++t.surface;
            const float d = estimate.at<float>(y, x);
            if (d > 0) t.errors.push_back(std::abs(d - g) / g);
        }
}

DepthAccuracy summarise(Tally& t) {
    DepthAccuracy a;
    a.surfacePixels = t.surface;
    a.estimatedPixels = t.errors.size();
    if (!t.errors.empty()) {
        const auto within = std::count_if(t.errors.begin(), t.errors.end(),
                                          [](float e) { return e < 0.01f; });
        a.within1Percent = static_cast<double>(within) / static_cast<double>(t.errors.size());
        auto mid = t.errors.begin() + static_cast<long>(t.errors.size() / 2);
        std::nth_element(t.errors.begin(), mid, t.errors.end());
        a.medianRelativeError = *mid;
    }
    if (t.surface) a.completeness = static_cast<double>(t.errors.size()) / static_cast<double>(t.surface);
    return a;
}

}  // namespace

DepthAccuracy compareDepth(const cv::Mat& estimate, const cv::Mat& truth) {
    Tally t;
    tally(estimate, truth, t);
    return summarise(t);
}

Status AccuracyTally::add(const StereoView& view, const cv::Mat& depth) {
    const std::filesystem::path file = m_dir / (std::filesystem::path(view.name).stem().string() + ".tiff");
    if (!std::filesystem::exists(file)) return {};
    const cv::Mat truth = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (truth.empty() || truth.type() != CV_32FC1) return makeError("{}: not a 32-bit float depth image", file.string());
    Tally t{std::move(m_errors), m_surface};
    tally(depth, truth, t);
    m_errors = std::move(t.errors);
    m_surface = t.surface;
    m_any = true;
    return {};
}

std::optional<DepthAccuracy> AccuracyTally::result() {
    if (!m_any) return std::nullopt;
    Tally t{std::move(m_errors), m_surface};
    const DepthAccuracy a = summarise(t);
    m_errors = std::move(t.errors);
    return a;
}

Result<std::optional<DepthAccuracy>> compareWithGroundTruth(const std::filesystem::path& gtDepthDir,
                                                            const std::vector<StereoView>& views,
                                                            const std::vector<DepthMap>& maps) {
    AccuracyTally tally(gtDepthDir);
    for (size_t v = 0; v < views.size(); ++v) TESSERA_CHECK(tally.add(views[v], maps[v].depth));
    return tally.result();
}

}  // namespace tessera::densify
