#pragma once
// Cameras for the ibr tests: a 640x480 pinhole looking at the origin from a given centre.

#include "tessera/ibr/Camera.h"

#include <Eigen/Geometry>

namespace tessera::ibr::test {

inline Intrinsics testIntrinsics() {
    return Intrinsics{500, 500, 320, 240, 640, 480};
}

// A camera at `centre` whose +z axis points at `target` and whose image +y is as close to
// `down` as possible (down must not be parallel to the view direction).
inline Camera lookAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& target,
                     const Eigen::Vector3d& down = Eigen::Vector3d(0, 1, 0)) {
    const Eigen::Vector3d z = (target - centre).normalized();
    const Eigen::Vector3d x = down.cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d r;  // rows: camera axes in world coordinates (world -> camera)
    r.row(0) = x.transpose();
    r.row(1) = y.transpose();
    r.row(2) = z.transpose();
    return Camera(testIntrinsics(), r, -r * centre);
}

}  // namespace tessera::ibr::test
