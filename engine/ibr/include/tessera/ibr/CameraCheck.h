#pragma once
// What a camera must be for Tessera to render from it, checked in one place: by the baker
// when it imports a capture (so that it never bakes a package the runtime refuses) and by the
// runtime when it opens a package (which may come from anywhere). The bounds are generous --
// they refuse only cameras that cannot be rendered, not unusual ones.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

// Fields of view (horizontal and vertical, degrees) a pinhole camera may have: open at 0 and
// 180 in principle; these margins keep the tangents involved finite and well conditioned.
inline constexpr double kMinFovDegrees = 0.01;
inline constexpr double kMaxFovDegrees = 179.0;
// A stored rotation quaternion's norm may differ from 1 by this much (rounding in text files).
inline constexpr double kQuaternionNormTolerance = 1e-3;
// Translations beyond this are absurd for any capture; a camera centre then stays within the
// keyframe limit of CameraPath.h (sqrt(3) * 1e8 < 1e9), so a default path always loads.
inline constexpr double kMaxTranslation = 1e8;

// Errors say what is wrong ("vertical field of view 180.0 degrees is outside (0.01, 179)");
// the caller prefixes the file and the camera or image.
Status checkIntrinsics(const Intrinsics& intrinsics);
Status checkPose(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation);
inline Status checkCamera(const Intrinsics& intrinsics, const Eigen::Quaterniond& rotation,
                          const Eigen::Vector3d& translation) {
    TESSERA_CHECK(checkIntrinsics(intrinsics));
    return checkPose(rotation, translation);
}

// The vertical and horizontal fields of view of a pinhole camera, degrees.
double verticalFovDegrees(const Intrinsics& intrinsics);
double horizontalFovDegrees(const Intrinsics& intrinsics);

}  // namespace tessera::ibr
