#include "tessera/ibr/PackageCamera.h"

#include "tessera/ibr/CameraCheck.h"

namespace tessera::ibr {

namespace {

Intrinsics intrinsicsOf(const format::CameraRecord& r) {
    Intrinsics k;
    k.fx = r.fx;
    k.fy = r.fy;
    k.cx = r.cx;
    k.cy = r.cy;
    k.width = static_cast<int>(r.width);
    k.height = static_cast<int>(r.height);
    return k;
}

}  // namespace

Status checkCameraRecord(const format::CameraRecord& r) {
    if (r.width > (1u << 20) || r.height > (1u << 20))
        return makeError("image size {}x{} is absurd", r.width, r.height);
    const Eigen::Quaterniond q(r.rotation[0], r.rotation[1], r.rotation[2], r.rotation[3]);
    return checkCamera(intrinsicsOf(r), q,
                       Eigen::Vector3d(r.translation[0], r.translation[1], r.translation[2]));
}

Camera cameraFromRecord(const format::CameraRecord& r) {
    const Intrinsics k = intrinsicsOf(r);
    const Eigen::Quaterniond q(r.rotation[0], r.rotation[1], r.rotation[2], r.rotation[3]);
    return Camera::fromColmap(k, q, Eigen::Vector3d(r.translation[0], r.translation[1], r.translation[2]));
}

}  // namespace tessera::ibr
