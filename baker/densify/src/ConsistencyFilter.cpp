#include "densify/ConsistencyFilter.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace tessera::densify {

std::vector<Agreement> agreeingViews(const std::vector<StereoView>& views,
                                     const std::vector<DepthMap>& maps, size_t ref, int x, int y,
                                     const ConsistencyOptions& options) {
    std::vector<Agreement> out;
    const float d = maps[ref].depth.at<float>(y, x);
    if (d <= 0) return out;
    const ibr::Camera& rc = views[ref].camera;
    const Eigen::Vector2d pixel(x + 0.5, y + 0.5);
    const Eigen::Vector3d world = rc.unproject(pixel, d);
    for (size_t n : views[ref].neighbours) {
        const ibr::Camera& nc = views[n].camera;
        const double projectedDepth = nc.depthOf(world);
        auto q = nc.project(world);
        if (!q || projectedDepth <= 0 || !nc.inImage(*q)) continue;
        const int qx = static_cast<int>(q->x()), qy = static_cast<int>(q->y());
        const float dn = maps[n].depth.at<float>(qy, qx);
        if (dn <= 0) continue;
        if (std::abs(dn - projectedDepth) > options.maxRelativeDepth * projectedDepth) continue;
        auto back = rc.project(nc.unproject(Eigen::Vector2d(qx + 0.5, qy + 0.5), dn));
        if (!back || (*back - pixel).norm() > options.maxReprojection) continue;
        out.push_back({n, qx, qy});
    }
    return out;
}

DepthMap filterView(const std::vector<StereoView>& views, const std::vector<DepthMap>& maps, size_t v,
                    const ConsistencyOptions& options) {
    DepthMap out;
    out.depth = maps[v].depth.clone();
    out.score = maps[v].score.clone();
    for (int y = 0; y < maps[v].depth.rows; ++y)
        for (int x = 0; x < maps[v].depth.cols; ++x) {
            if (maps[v].depth.at<float>(y, x) <= 0) continue;
            if (agreeingViews(views, maps, v, x, y, options).size() <
                static_cast<size_t>(options.minConsistentViews)) {
                out.depth.at<float>(y, x) = 0;
                out.score.at<float>(y, x) = 0;
            }
        }
    return out;
}

std::vector<DepthMap> filterConsistent(const std::vector<StereoView>& views,
                                       const std::vector<DepthMap>& maps,
                                       const ConsistencyOptions& options) {
    std::vector<DepthMap> out(maps.size());
    tbb::parallel_for(size_t{0}, maps.size(), [&](size_t v) { out[v] = filterView(views, maps, v, options); });
    return out;
}

}  // namespace tessera::densify
