#include "densify/Fusion.h"

#include <algorithm>

namespace tessera::densify {

void fuseView(const std::vector<StereoView>& views, const std::vector<DepthMap>& maps, std::vector<cv::Mat>& used,
              size_t v, const ConsistencyOptions& consistency, const FusionOptions& options, FusionSink& sink) {
    const int step = std::max(1, options.step);
    const cv::Mat& depth = maps[v].depth;
    std::vector<float> errors;
    for (int y = step / 2; y < depth.rows; y += step)
        for (int x = step / 2; x < depth.cols; x += step) {
            const float d = depth.at<float>(y, x);
            if (d <= 0 || used[v].at<uchar>(y, x)) continue;
            const auto agreeing = agreeingViews(views, maps, v, x, y, consistency);
            if (agreeing.size() < static_cast<size_t>(consistency.minConsistentViews)) continue;
            struct Sample {
                size_t view;
                Eigen::Vector2d pixel;
            };
            std::vector<Sample> samples{{v, Eigen::Vector2d(x + 0.5, y + 0.5)}};
            Eigen::Vector3d sum = views[v].camera.unproject(samples[0].pixel, d);
            for (const Agreement& a : agreeing) {
                const Eigen::Vector2d q(a.x + 0.5, a.y + 0.5);
                sum += views[a.view].camera.unproject(q, maps[a.view].depth.at<float>(a.y, a.x));
                samples.push_back({a.view, q});
                if (!used[a.view].empty()) used[a.view].at<uchar>(a.y, a.x) = 1;
            }
            const Eigen::Vector3d mean = sum / static_cast<double>(samples.size());
            FusedPoint point;
            errors.clear();
            point.position = mean.cast<float>();
            const cv::Vec3b bgr = views[v].colour.at<cv::Vec3b>(y, x);
            point.rgb = {bgr[2], bgr[1], bgr[0]};
            for (const Sample& s : samples) {
                point.visibleIn.push_back(views[s.view].visIndex);
                if (auto p = views[s.view].camera.project(mean))
                    errors.push_back(
                        static_cast<float>((*p - s.pixel).norm() * views[s.view].scaleToOriginal));
            }
            std::sort(point.visibleIn.begin(), point.visibleIn.end());
            sink.add(std::move(point), errors);
        }
}

FusionResult fuseDepthMaps(const std::vector<StereoView>& views, const std::vector<DepthMap>& maps,
                           const ConsistencyOptions& consistency, const FusionOptions& options) {
    FusionResult result;
    std::vector<cv::Mat> used(views.size());
    for (size_t v = 0; v < views.size(); ++v) used[v] = cv::Mat::zeros(maps[v].depth.size(), CV_8UC1);
    for (size_t v = 0; v < views.size(); ++v) fuseView(views, maps, used, v, consistency, options, result);
    return result;
}

}  // namespace tessera::densify
