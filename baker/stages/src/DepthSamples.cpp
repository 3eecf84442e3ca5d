#include "stages/DepthSamples.h"

#include "StageTimer.h"

#include <algorithm>
#include <cmath>

namespace tessera::baker {

double medianDepth(const std::vector<DepthSample>& samples) {
    if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::vector<double> depths;
    depths.reserve(samples.size());
    for (const DepthSample& s : samples) depths.push_back(s.depth);
    const size_t mid = depths.size() / 2;
    std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(mid),
                     depths.end());
    const double upper = depths[mid];
    if (depths.size() % 2 == 1) return upper;
    const double lower =
        *std::max_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

Result<DepthSampleResult> computeDepthSamples(const SuperpixelResult& superpixels,
                                              const ibr::Camera& camera,
                                              const std::vector<PointObservation>& observations,
                                              const DepthSampleOptions& options) {
    StageTimer timer;
    const cv::Mat& labels = superpixels.labels;
    if (labels.type() != CV_32S)
        return makeError("depth samples: label map type {} is not CV_32S", labels.type());
    if (labels.cols != camera.width() || labels.rows != camera.height())
        return makeError("depth samples: label map {}x{} does not match the camera's {}x{}",
                         labels.cols, labels.rows, camera.width(), camera.height());
    if (!(options.maxReprojectionErrorPx >= 0))
        return makeError("depth samples: max reprojection error {} is negative",
                         options.maxReprojectionErrorPx);

    if (!(options.minWellSeenShare >= 0 && options.minWellSeenShare <= 1))
        return makeError("depth samples: min well-seen share {} is not in [0, 1]", options.minWellSeenShare);
    DepthSampleResult out;
    const int n = superpixels.count();
    out.samples.resize(n);
    // Per superpixel, whether each sample is weak (fewer than minViews views), and how many
    // of its samples are not.
    std::vector<std::vector<bool>> weak(n);
    std::vector<int> wellSeen(n, 0);
    int64_t counted = 0, weakCount = 0;  // dense samples, and the weak ones among them
    const double maxError2 = options.maxReprojectionErrorPx * options.maxReprojectionErrorPx;
    for (const PointObservation& obs : observations) {
        if (!obs.world.allFinite() || !obs.pixel.allFinite()) {
            ++out.droppedBehind;
            continue;
        }
        const double depth = camera.depthOf(obs.world);
        const std::optional<Eigen::Vector2d> projected = camera.project(obs.world);
        if (!(depth > options.minDepth) || !projected || !projected->allFinite()) {
            ++out.droppedBehind;
            continue;
        }
        if (!camera.inImage(*projected)) {
            ++out.droppedOutside;
            continue;
        }
        if ((*projected - obs.pixel).squaredNorm() > maxError2) {
            ++out.droppedReprojection;
            continue;
        }
        // Pixel-centre convention: pixel (x, y) covers [x, x + 1) x [y, y + 1).
        const int x = static_cast<int>(std::floor(projected->x()));
        const int y = static_cast<int>(std::floor(projected->y()));
        const int id = labels.at<int>(y, x);
        if (id < 0 || id >= n)
            return makeError("depth samples: label map has id {} at ({}, {}), outside 0..{}", id, x,
                             y, n - 1);
        out.samples[id].push_back(DepthSample{*projected, depth, obs.pointId, false});
        const bool isWeak = obs.views != 0 && obs.views < options.minViews;
        counted += obs.views != 0;
        weakCount += isWeak;
        weak[id].push_back(isWeak);
        wellSeen[id] += !isWeak;
        ++out.kept;
    }
    if (counted > 0) out.wellSeenShare = static_cast<double>(counted - weakCount) / counted;
    const bool dropWeak = counted > 0 && out.wellSeenShare >= options.minWellSeenShare;
    for (int id = 0; dropWeak && id < n; ++id) {
        if (wellSeen[id] == out.count(id)) continue;
        if (wellSeen[id] == 0 && out.count(id) >= options.minWeakSamples) continue;
        std::vector<DepthSample>& samples = out.samples[id];
        size_t k = 0;
        for (size_t i = 0; i < samples.size(); ++i)
            if (!weak[id][i]) samples[k++] = samples[i];
        out.droppedWeak += static_cast<int>(samples.size() - k);
        out.kept -= static_cast<int>(samples.size() - k);
        samples.resize(k);
    }
    out.medianDepth.resize(n);
    for (int id = 0; id < n; ++id) out.medianDepth[id] = medianDepth(out.samples[id]);
    out.seconds = timer.seconds();
    return out;
}

}  // namespace tessera::baker
