#include "tessera/ibr/ViewSelection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tessera::ibr {

double viewScore(const ViewPose& novel, const ViewPose& view, const ViewSelectionOptions& options) {
    constexpr double kReject = std::numeric_limits<double>::infinity();
    const double fn = novel.forward.norm(), fv = view.forward.norm();
    if (!(fn > 0) || !(fv > 0) || !view.centre.allFinite() || !view.forward.allFinite())
        return kReject;
    const double c = std::clamp(novel.forward.dot(view.forward) / (fn * fv), -1.0, 1.0);
    const double angle = std::acos(c);
    if (!(angle * 180.0 / std::numbers::pi <= options.maxAngleDegrees)) return kReject;
    const double scale = options.distanceScale > 0 ? options.distanceScale : 1.0;
    const double score = (view.centre - novel.centre).norm() / scale + options.angleWeight * angle;
    return std::isfinite(score) ? score : kReject;
}

std::vector<int> selectViews(const ViewPose& novel, std::span<const ViewPose> views,
                             const ViewSelectionOptions& options) {
    std::vector<std::pair<double, int>> scored;
    for (std::size_t i = 0; i < views.size(); ++i) {
        const double s = viewScore(novel, views[i], options);
        if (std::isfinite(s)) scored.emplace_back(s, int(i));
    }
    std::sort(scored.begin(), scored.end());  // (score, index): ties to the lower index
    std::vector<int> out;
    for (std::size_t i = 0; i < scored.size() && int(i) < options.count; ++i)
        out.push_back(scored[i].second);
    return out;
}

double medianCameraSpacing(std::span<const ViewPose> views) {
    std::vector<double> nearest;
    for (std::size_t i = 0; i < views.size(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < views.size(); ++j)
            if (j != i) best = std::min(best, (views[i].centre - views[j].centre).norm());
        if (std::isfinite(best)) nearest.push_back(best);
    }
    if (nearest.empty()) return 1.0;
    std::sort(nearest.begin(), nearest.end());
    const double m = nearest[nearest.size() / 2];
    return m > 0 ? m : 1.0;
}

}  // namespace tessera::ibr
