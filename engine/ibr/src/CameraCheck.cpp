#include "tessera/ibr/CameraCheck.h"

#include <cmath>
#include <numbers>

namespace tessera::ibr {
namespace {

double fovDegrees(double pixels, double focal) {
    return 2.0 * std::atan(0.5 * pixels / focal) * 180.0 / std::numbers::pi;
}

}  // namespace

double verticalFovDegrees(const Intrinsics& in) { return fovDegrees(in.height, in.fy); }
double horizontalFovDegrees(const Intrinsics& in) { return fovDegrees(in.width, in.fx); }

Status checkIntrinsics(const Intrinsics& in) {
    if (in.width < 1 || in.height < 1)
        return makeError("image size {}x{} is empty", in.width, in.height);
    if (!std::isfinite(in.fx) || !std::isfinite(in.fy) || !(in.fx > 0) || !(in.fy > 0))
        return makeError("focal length ({:g}, {:g}) must be positive and finite", in.fx, in.fy);
    for (const auto& [fov, axis] : {std::pair{horizontalFovDegrees(in), "horizontal"},
                                    std::pair{verticalFovDegrees(in), "vertical"}})
        if (!(fov >= kMinFovDegrees && fov <= kMaxFovDegrees))
            return makeError("focal length ({:g}, {:g}) gives a {} field of view of {:.6g} "
                             "degrees, outside [{:g}, {:g}]",
                             in.fx, in.fy, axis, fov, kMinFovDegrees, kMaxFovDegrees);
    // A principal point far outside the image is a broken calibration, not a lens.
    if (!std::isfinite(in.cx) || !std::isfinite(in.cy) || in.cx < -in.width ||
        in.cx > 2.0 * in.width || in.cy < -in.height || in.cy > 2.0 * in.height)
        return makeError("principal point ({:g}, {:g}) is far outside the {}x{} image", in.cx,
                         in.cy, in.width, in.height);
    return {};
}

Status checkPose(const Eigen::Quaterniond& q, const Eigen::Vector3d& t) {
    if (!q.coeffs().allFinite()) return makeError("rotation quaternion is not finite");
    if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance)
        return makeError("rotation quaternion (w {:g}, x {:g}, y {:g}, z {:g}) has norm {:g}, "
                         "not 1",
                         q.w(), q.x(), q.y(), q.z(), q.norm());
    if (!t.allFinite()) return makeError("translation is not finite");
    if (t.cwiseAbs().maxCoeff() > kMaxTranslation)
        return makeError("translation ({:g}, {:g}, {:g}) is absurd (beyond {:g})", t.x(), t.y(),
                         t.z(), kMaxTranslation);
    return {};
}

}  // namespace tessera::ibr
