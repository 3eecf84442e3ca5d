#include "SynthPoints.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace tessera::synth {
namespace {

double localContrast(const ViewRender& r, int cx, int cy) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int y = std::max(0, cy - 3); y <= std::min(r.height - 1, cy + 3); ++y)
        for (int x = std::max(0, cx - 3); x <= std::min(r.width - 1, cx + 3); ++x) {
            const size_t i =
                (static_cast<size_t>(y) * static_cast<size_t>(r.width) + static_cast<size_t>(x)) *
                3;
            const double l = 0.299 * r.rgb[i] + 0.587 * r.rgb[i + 1] + 0.114 * r.rgb[i + 2];
            sum += l;
            sum2 += l * l;
            ++n;
        }
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

Vec3 toVec3(const Eigen::Vector3d& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// Does view `camera` see the surface point (with normal n) un-occluded?
bool sees(const SynthScene& scene, const SynthView& view, const Eigen::Vector3d& point, const Vec3& n,
          double minCos) {
    const ibr::Camera& camera = view.camera;
    const auto pixel = projectThroughLens(camera, view.lens, point);
    if (!pixel || !camera.inImage(*pixel)) return false;
    const Eigen::Vector3d c = camera.centre();
    const Eigen::Vector3d toPoint = point - c;
    const double dist = toPoint.norm();
    const Vec3 dir = toVec3(toPoint / dist);
    if (std::abs(dot(dir, n)) < minCos) return false;
    // The surface must face this camera too (two-sided leaves seen from behind do not match).
    if (dot(dir, n) > 0) return false;
    const Ray ray{toVec3(c), dir};
    return !scene.occluded(ray, static_cast<float>(dist - std::max(1e-3, 1e-3 * dist)));
}

// The sampling grid of a view: cells of `step` pixels.
struct Grid {
    double step = 0;
    int cols = 0, rows = 0;
};

Grid gridOf(const ibr::Camera& cam, const PointCloudOptions& o) {
    Grid g;
    g.step = std::max(1.5, o.gridSpacingPx * cam.width() / 960.0);
    g.cols = static_cast<int>(cam.width() / g.step);
    g.rows = static_cast<int>(cam.height() / g.step);
    return g;
}

// The candidate of one grid cell, if it is kept. `seed` is the view's.
std::optional<PointCandidate> sampleCell(const SynthScene& scene,
                                         const std::vector<SynthView>& views,
                                         const ViewRender& render, size_t viewIndex,
                                         const Grid& grid, int gx, int gy,
                                         const PointCloudOptions& o, uint64_t seed) {
    const ibr::Camera& cam = views[viewIndex].camera;
    Rng rng(hashCombine(seed, hashCombine(viewIndex, static_cast<uint64_t>(gy) * 65536 + gx)));
    const double px = (gx + rng.uniform()) * grid.step, py = (gy + rng.uniform()) * grid.step;
    const Ray ray = cameraRay(cam, views[viewIndex].lens, px, py);
    const SurfaceHit hit = scene.trace(ray);
    if (hit.sky) return std::nullopt;
    const MaterialRecipe& m = scene.recipe().materials[static_cast<size_t>(hit.material)];
    if (rng.uniform() >= m.mvsReliability) return std::nullopt;
    const int ix = std::min(cam.width() - 1, static_cast<int>(px));
    const int iy = std::min(cam.height() - 1, static_cast<int>(py));
    if (localContrast(render, ix, iy) < o.contrastThreshold) return std::nullopt;
    const Eigen::Vector3d truth(hit.point.x, hit.point.y, hit.point.z);
    std::vector<uint32_t> seeing;
    for (size_t j = 0; j < views.size(); ++j)
        if (sees(scene, views[j], truth, hit.normal, o.minGrazingCos))
            seeing.push_back(static_cast<uint32_t>(j));
    if (seeing.size() < 2) return std::nullopt;

    PointCandidate c;
    const double depth = cam.depthOf(truth);
    const Eigen::Vector3d rayDir(ray.dir.x, ray.dir.y, ray.dir.z);
    c.position = truth + Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) *
                             (o.positionNoise * depth);
    if (rng.uniform() < o.outlierFraction) {
        const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
        c.position += rayDir * (sign * depth * rng.uniform(0.05, 0.25));
        c.outlier = true;
    }
    const size_t pi =
        (static_cast<size_t>(iy) * static_cast<size_t>(cam.width()) + static_cast<size_t>(ix)) * 3;
    c.colour = {render.rgb[pi], render.rgb[pi + 1], render.rgb[pi + 2]};
    double errorSum = 0;
    for (uint32_t j : seeing) {
        const auto proj = projectThroughLens(views[j].camera, views[j].lens, c.position);
        if (!proj) continue;
        // Gaussian truncated at 3 sigma, so every observation stays within its noise.
        const Eigen::Vector2d noise(std::clamp(rng.normal(), -3.0, 3.0) * o.pixelNoise,
                                    std::clamp(rng.normal(), -3.0, 3.0) * o.pixelNoise);
        const Eigen::Vector2d obs = *proj + noise;
        if (!views[j].camera.inImage(obs)) continue;
        c.observations.emplace_back(j, obs);
        errorSum += noise.norm();
    }
    if (c.observations.size() < 2) return std::nullopt;
    c.error = errorSum / static_cast<double>(c.observations.size());
    return c;
}

}  // namespace

std::vector<std::vector<PointCandidate>> samplePoints(const SynthScene& scene,
                                                      const std::vector<SynthView>& views,
                                                      std::span<const ViewRender> renders,
                                                      size_t first,
                                                      const PointCloudOptions& options,
                                                      uint64_t seed) {
    // One task per grid row of every view, so that a few views keep every thread busy.
    struct Row {
        size_t view = 0;  // in the batch
        int gy = 0;
    };
    std::vector<Grid> grids;
    std::vector<Row> rows;
    for (size_t v = 0; v < renders.size(); ++v) {
        grids.push_back(gridOf(views[first + v].camera, options));
        for (int gy = 0; gy < grids.back().rows; ++gy) rows.push_back({v, gy});
    }
    std::vector<std::vector<PointCandidate>> perRow(rows.size());
    tbb::parallel_for(size_t{0}, rows.size(), [&](size_t r) {
        const size_t v = rows[r].view, viewIndex = first + v;
        const uint64_t viewSeed = hashCombine(seed, 0x3000 + viewIndex);
        for (int gx = 0; gx < grids[v].cols; ++gx)
            if (auto c = sampleCell(scene, views, renders[v], viewIndex, grids[v], gx, rows[r].gy,
                                    options, viewSeed))
                perRow[r].push_back(std::move(*c));
    });
    std::vector<std::vector<PointCandidate>> perView(renders.size());
    for (size_t r = 0; r < rows.size(); ++r) {
        std::vector<PointCandidate>& out = perView[rows[r].view];
        out.insert(out.end(), std::make_move_iterator(perRow[r].begin()),
                   std::make_move_iterator(perRow[r].end()));
        std::vector<PointCandidate>().swap(perRow[r]);
    }
    return perView;
}

}  // namespace tessera::synth
