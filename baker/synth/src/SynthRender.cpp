#include "synth/SynthRender.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "Shading.h"

namespace tessera::synth {
namespace {

uint8_t toSrgb8(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
    return static_cast<uint8_t>(std::lround(s * 255.0f));
}

}  // namespace

std::vector<std::pair<float, float>> stratifiedPattern(int samples) {
    const int n = std::max(1, samples);
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const int rows = (n + cols - 1) / cols;
    std::vector<std::pair<float, float>> pattern;
    for (int i = 0; i < n; ++i)
        pattern.emplace_back((static_cast<float>(i % cols) + 0.5f) / static_cast<float>(cols),
                             (static_cast<float>(i / cols) + 0.5f) / static_cast<float>(rows));
    return pattern;
}

Ray cameraRay(const ibr::Camera& camera, double px, double py) {
    const Eigen::Vector3d d = camera.rayDirection(Eigen::Vector2d(px, py));
    const Eigen::Vector3d c = camera.centre();
    return Ray{
        Vec3{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())},
        Vec3{static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())}};
}

Ray cameraRay(const ibr::Camera& camera, const ibr::Lens& lens, double px, double py) {
    if (lens.isPinhole()) return cameraRay(camera, px, py);
    const ibr::Intrinsics& k = camera.intrinsics();
    const Eigen::Vector2d distorted((px - k.cx) / k.fx, (py - k.cy) / k.fy);
    const Eigen::Vector2d n = lens.undistort(distorted).value_or(distorted);
    return cameraRay(camera, k.fx * n.x() + k.cx, k.fy * n.y() + k.cy);
}

std::optional<Eigen::Vector2d> projectThroughLens(const ibr::Camera& camera, const ibr::Lens& lens,
                                                  const Eigen::Vector3d& world) {
    auto pixel = camera.project(world);
    if (!pixel || lens.isPinhole()) return pixel;
    const ibr::Intrinsics& k = camera.intrinsics();
    const Eigen::Vector2d d = lens.distort(Eigen::Vector2d((pixel->x() - k.cx) / k.fx, (pixel->y() - k.cy) / k.fy));
    return Eigen::Vector2d(k.fx * d.x() + k.cx, k.fy * d.y() + k.cy);
}

ViewRender renderView(const SynthScene& scene, const ibr::Camera& camera, int samples, const ibr::Lens& lens) {
    ViewRender out;
    out.width = camera.width();
    out.height = camera.height();
    const size_t pixels = static_cast<size_t>(out.width) * static_cast<size_t>(out.height);
    out.rgb.resize(pixels * 3);
    out.depth.resize(pixels);
    out.classes.resize(pixels);
    const auto pattern = stratifiedPattern(samples);
    const Eigen::Vector3d forward = camera.forward();
    const Vec3 fwd{static_cast<float>(forward.x()), static_cast<float>(forward.y()),
                   static_cast<float>(forward.z())};
    const float weight = 1.0f / static_cast<float>(pattern.size());

    tbb::parallel_for(
        tbb::blocked_range<int>(0, out.height), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y < rows.end(); ++y) {
                for (int x = 0; x < out.width; ++x) {
                    const size_t i = static_cast<size_t>(y) * static_cast<size_t>(out.width) +
                                     static_cast<size_t>(x);
                    // Ground truth from the exact pixel centre.
                    const Ray centreRay = cameraRay(camera, lens, x + 0.5, y + 0.5);
                    const SurfaceHit centre = scene.trace(centreRay);
                    out.depth[i] = centre.sky ? 0.0f : centre.t * dot(centreRay.dir, fwd);
                    out.classes[i] = static_cast<uint8_t>(centre.surfaceClass);
                    Vec3 sum;
                    for (const auto& [sx, sy] : pattern)
                        sum += shadeRay(scene, cameraRay(camera, lens, x + sx, y + sy));
                    sum = sum * weight;
                    out.rgb[i * 3 + 0] = toSrgb8(sum.x);
                    out.rgb[i * 3 + 1] = toSrgb8(sum.y);
                    out.rgb[i * 3 + 2] = toSrgb8(sum.z);
                }
            }
        });
    return out;
}

}  // namespace tessera::synth
