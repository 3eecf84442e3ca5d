#include "synth/SynthPoints.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace tessera::synth {
namespace {

struct Candidate {
    Eigen::Vector3d position;  // perturbed
    std::array<uint8_t, 3> colour{};
    bool outlier = false;
    std::vector<std::pair<uint32_t, Eigen::Vector2d>> observations;  // view index, pixel
    double error = 0;
};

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
bool sees(const SynthScene& scene, const ibr::Camera& camera, const Eigen::Vector3d& point,
          const Vec3& n, double minCos) {
    const auto pixel = camera.project(point);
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

std::vector<Candidate> sampleView(const SynthScene& scene, const std::vector<SynthView>& views,
                                  const std::vector<ViewRender>& renders, size_t viewIndex,
                                  const PointCloudOptions& o, uint64_t seed) {
    const ibr::Camera& cam = views[viewIndex].camera;
    const ViewRender& render = renders[viewIndex];
    const double step = std::max(1.5, o.gridSpacingPx * cam.width() / 960.0);
    const int cols = static_cast<int>(cam.width() / step);
    const int rows = static_cast<int>(cam.height() / step);
    std::vector<Candidate> out;
    for (int gy = 0; gy < rows; ++gy)
        for (int gx = 0; gx < cols; ++gx) {
            Rng rng(
                hashCombine(seed, hashCombine(viewIndex, static_cast<uint64_t>(gy) * 65536 + gx)));
            const double px = (gx + rng.uniform()) * step, py = (gy + rng.uniform()) * step;
            const Ray ray = cameraRay(cam, px, py);
            const SurfaceHit hit = scene.trace(ray);
            if (hit.sky) continue;
            const MaterialRecipe& m = scene.recipe().materials[static_cast<size_t>(hit.material)];
            if (rng.uniform() >= m.mvsReliability) continue;
            const int ix = std::min(cam.width() - 1, static_cast<int>(px));
            const int iy = std::min(cam.height() - 1, static_cast<int>(py));
            if (localContrast(render, ix, iy) < o.contrastThreshold) continue;
            const Eigen::Vector3d truth(hit.point.x, hit.point.y, hit.point.z);
            int seen = 0;
            std::vector<uint32_t> seeing;
            for (size_t j = 0; j < views.size(); ++j)
                if (sees(scene, views[j].camera, truth, hit.normal, o.minGrazingCos)) {
                    seeing.push_back(static_cast<uint32_t>(j));
                    ++seen;
                }
            if (seen < 2) continue;

            Candidate c;
            const double depth = cam.depthOf(truth);
            const Eigen::Vector3d rayDir(ray.dir.x, ray.dir.y, ray.dir.z);
            c.position = truth + Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) *
                                     (o.positionNoise * depth);
            if (rng.uniform() < o.outlierFraction) {
                const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
                c.position += rayDir * (sign * depth * rng.uniform(0.05, 0.25));
                c.outlier = true;
            }
            const size_t pi = (static_cast<size_t>(iy) * static_cast<size_t>(cam.width()) +
                               static_cast<size_t>(ix)) *
                              3;
            c.colour = {render.rgb[pi], render.rgb[pi + 1], render.rgb[pi + 2]};
            double errorSum = 0;
            for (uint32_t j : seeing) {
                const auto proj = views[j].camera.project(c.position);
                if (!proj) continue;
                // Gaussian truncated at 3 sigma, so every observation stays within its noise.
                const Eigen::Vector2d noise(std::clamp(rng.normal(), -3.0, 3.0) * o.pixelNoise,
                                            std::clamp(rng.normal(), -3.0, 3.0) * o.pixelNoise);
                const Eigen::Vector2d obs = *proj + noise;
                if (!views[j].camera.inImage(obs)) continue;
                c.observations.emplace_back(j, obs);
                errorSum += noise.norm();
            }
            if (c.observations.size() < 2) continue;
            c.error = errorSum / static_cast<double>(c.observations.size());
            out.push_back(std::move(c));
        }
    return out;
}

}  // namespace

PointCloudStats makePointCloud(const SynthScene& scene, const std::vector<SynthView>& views,
                               const std::vector<ViewRender>& renders,
                               const PointCloudOptions& options, uint64_t seed,
                               colmap::Model& model, Progress* progress) {
    std::vector<std::vector<Candidate>> perView(views.size());
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t i) {
        perView[i] = sampleView(scene, views, renders, i, options, hashCombine(seed, 0x3000 + i));
        if (progress) progress->advance();
    });
    // Merge in view order: ids and observation indices do not depend on scheduling.
    PointCloudStats stats;
    uint64_t nextId = 1;
    for (auto& candidates : perView) {
        for (Candidate& c : candidates) {
            colmap::Point3D p;
            p.id = nextId++;
            p.position = c.position;
            p.colour = c.colour;
            p.error = c.error;
            for (const auto& [view, xy] : c.observations) {
                colmap::Image& image = model.images.at(view + 1);
                p.track.push_back({image.id, static_cast<uint32_t>(image.observations.size())});
                image.observations.push_back({xy, p.id});
            }
            stats.observations += c.observations.size();
            if (c.outlier) {
                ++stats.outliers;
                stats.outlierIds.push_back(p.id);
            }
            model.points.emplace(p.id, std::move(p));
        }
        std::vector<Candidate>().swap(candidates);  // merged: the model holds it now
    }
    stats.points = model.points.size();
    return stats;
}

}  // namespace tessera::synth
