#include "tessera/ibr/PackageCamera.h"

namespace tessera::ibr {

Camera cameraFromRecord(const format::CameraRecord& r) {
    Intrinsics k;
    k.fx = r.fx;
    k.fy = r.fy;
    k.cx = r.cx;
    k.cy = r.cy;
    k.width = static_cast<int>(r.width);
    k.height = static_cast<int>(r.height);
    const Eigen::Quaterniond q(r.rotation[0], r.rotation[1], r.rotation[2], r.rotation[3]);
    return Camera::fromColmap(k, q, Eigen::Vector3d(r.translation[0], r.translation[1], r.translation[2]));
}

}  // namespace tessera::ibr
