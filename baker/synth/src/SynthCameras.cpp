#include "SynthCameras.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tessera::synth {
namespace {

constexpr double kDegrees = 3.14159265358979323846 / 180.0;

Eigen::Vector3d toEigen(const Vec3& v) {
    return {v.x, v.y, v.z};
}

// World y is up; the camera looks along `forward` with x right and y down (COLMAP).
Eigen::Matrix3d lookRotation(const Eigen::Vector3d& forward) {
    const Eigen::Vector3d f = forward.normalized();
    const Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitY()).normalized();
    const Eigen::Vector3d down = f.cross(right);
    Eigen::Matrix3d r;
    r.row(0) = right.transpose();
    r.row(1) = down.transpose();
    r.row(2) = f.transpose();
    return r;
}

// Small rotation about the camera's own axes (yaw, pitch, roll in radians).
Eigen::Matrix3d cameraTurn(double yaw, double pitch, double roll) {
    return (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()))
        .toRotationMatrix();
}

ibr::Camera placeCamera(const ibr::Intrinsics& k, const Eigen::Vector3d& centre,
                        const Eigen::Matrix3d& rotation) {
    return ibr::Camera(k, rotation, -rotation * centre);
}

struct Walk {
    Eigen::Vector3d start, end, forward;
    Eigen::Vector3d at(double t) const { return start + (end - start) * t; }
};

Walk walkOf(const CameraRecipe& r) {
    Walk w{toEigen(r.pathStart), toEigen(r.pathEnd), {}};
    w.forward = (toEigen(r.lookAt) - (w.start + w.end) * 0.5).normalized();
    return w;
}

// Hand-held jitter: a normal offset in position and small random turns, clamped to 2 sigma.
ibr::Camera jittered(const CameraRecipe& r, const ibr::Intrinsics& k, const Eigen::Vector3d& centre,
                     const Eigen::Vector3d& forward, double extraYaw, Rng& rng) {
    auto clamped = [&rng]() { return std::clamp(rng.normal(), -2.0, 2.0); };
    const Eigen::Vector3d offset(clamped(), clamped(), clamped());
    const double a = r.jitterRotationDegrees * kDegrees;
    const Eigen::Matrix3d turn =
        cameraTurn(extraYaw + a * clamped(), a * clamped(), a * 0.5 * clamped());
    return placeCamera(k, centre + offset * r.jitterPosition, turn * lookRotation(forward));
}

// "view_007.png": at least 3 digits, more when there are more views, so that name order (the
// order of views in a capture) is walk order.
std::string viewName(const char* prefix, int index, int count) {
    const int digits = std::max(3, static_cast<int>(std::to_string(std::max(0, count - 1)).size()));
    return fmt::format("{}_{:0{}d}.png", prefix, index, digits);
}

}  // namespace

ibr::Intrinsics synthIntrinsics(const CameraRecipe& recipe, int width, int height) {
    const double f = 0.5 * width / std::tan(0.5 * recipe.fovXDegrees * kDegrees);
    return ibr::Intrinsics{f, f, 0.5 * width, 0.5 * height, width, height};
}

std::vector<SynthView> makeInputViews(const CameraRecipe& recipe, const ibr::Intrinsics& k,
                                      int count, uint64_t seed) {
    const Walk walk = walkOf(recipe);
    std::vector<SynthView> views;
    for (int i = 0; i < count; ++i) {
        Rng rng(hashCombine(seed, 0x1000 + static_cast<uint64_t>(i)));
        const double t = count > 1 ? static_cast<double>(i) / (count - 1) : 0.5;
        views.push_back({viewName("view", i, count),
                         jittered(recipe, k, walk.at(t), walk.forward, 0.0, rng), true, {}});
    }
    return views;
}

std::vector<SynthView> makeTestViews(const CameraRecipe& recipe, const ibr::Intrinsics& k,
                                     int count, uint64_t seed) {
    const Walk walk = walkOf(recipe);
    const int onPath = (count + 1) / 2;
    const int offPath = count - onPath;
    const Eigen::Vector3d flat =
        Eigen::Vector3d(walk.forward.x(), 0, walk.forward.z()).normalized();
    std::vector<SynthView> views;
    for (int i = 0; i < count; ++i) {
        Rng rng(hashCombine(seed, 0x2000 + static_cast<uint64_t>(i)));
        if (i < onPath) {
            // Between input views, spread over the walk.
            const double t = (i + 0.5) / onPath;
            views.push_back({viewName("test", i, count),
                             jittered(recipe, k, walk.at(t), walk.forward, 0.0, rng), true, {}});
            continue;
        }
        const int j = i - onPath;
        const double t = (j + 0.5) / std::max(1, offPath);
        // Alternately step forward towards the scene and back off the walk, turned left/right.
        const bool forward = j % 2 == 0;
        const Eigen::Vector3d centre =
            walk.at(t) + flat * (forward ? recipe.offPathForward : -recipe.offPathSideways);
        const double yaw = (j % 4 < 2 ? 1.0 : -1.0) * recipe.offPathRotationDegrees * kDegrees;
        views.push_back({viewName("test", i, count),
                         jittered(recipe, k, centre, walk.forward, yaw, rng), false, {}});
    }
    return views;
}

}  // namespace tessera::synth
