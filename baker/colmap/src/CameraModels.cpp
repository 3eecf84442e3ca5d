// COLMAP's camera models: their pinhole part here, their distortion in ibr::Lens.
#include "colmap/CameraModels.h"

#include <cassert>
#include <cmath>

namespace tessera::colmap {
namespace {

// Index of the first distortion parameter: after f, cx, cy or fx, fy, cx, cy.
size_t extraOffset(CameraModel model) {
    return static_cast<size_t>(cameraModelParamCount(model) - ibr::lensCoefficientCount(static_cast<ibr::LensModel>(model)));
}

}  // namespace

bool isPinholeModel(CameraModel model) {
    return model == CameraModel::SimplePinhole || model == CameraModel::Pinhole;
}

PinholeIntrinsics pinholeIntrinsics(const Camera& camera) {
    assert(camera.params.size() == static_cast<size_t>(cameraModelParamCount(camera.model)));
    const auto& p = camera.params;
    PinholeIntrinsics k;
    if (extraOffset(camera.model) == 3) {
        k.fx = k.fy = p[0];
        k.cx = p[1];
        k.cy = p[2];
    } else {
        k.fx = p[0];
        k.fy = p[1];
        k.cx = p[2];
        k.cy = p[3];
    }
    k.exact = isPinholeModel(camera.model);
    return k;
}

ibr::Lens lensOf(const Camera& camera) {
    assert(camera.params.size() == static_cast<size_t>(cameraModelParamCount(camera.model)));
    ibr::Lens lens;
    lens.model = static_cast<ibr::LensModel>(camera.model);
    lens.coefficients.assign(camera.params.begin() + static_cast<std::ptrdiff_t>(extraOffset(camera.model)),
                             camera.params.end());
    return lens;
}

Eigen::Vector2d distortNormalized(const Camera& camera, const Eigen::Vector2d& uv) {
    return lensOf(camera).distort(uv);
}

Eigen::Vector2d projectNormalized(const Camera& camera, const Eigen::Vector2d& normalized) {
    const PinholeIntrinsics k = pinholeIntrinsics(camera);
    const Eigen::Vector2d d = distortNormalized(camera, normalized);
    return {k.fx * d.x() + k.cx, k.fy * d.y() + k.cy};
}

std::optional<Eigen::Vector2d> projectCameraPoint(const Camera& camera,
                                                  const Eigen::Vector3d& pointInCamera) {
    if (!(pointInCamera.z() > 0)) return std::nullopt;
    return projectNormalized(camera, pointInCamera.head<2>() / pointInCamera.z());
}

std::optional<Eigen::Vector2d> unprojectPixel(const Camera& camera, const Eigen::Vector2d& pixel) {
    const PinholeIntrinsics k = pinholeIntrinsics(camera);
    const Eigen::Vector2d target((pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy);
    return lensOf(camera).undistort(target);
}

}  // namespace tessera::colmap
