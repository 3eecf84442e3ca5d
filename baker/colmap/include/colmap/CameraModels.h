#pragma once
// The projection maths of COLMAP's camera models, for reprojection checks and for the
// undistortion of the baker: normalized camera coordinates (x/z, y/z) -> pixels including
// distortion, and back. Pixels follow COLMAP's convention (the centre of the top-left pixel
// is (0.5, 0.5)). The camera must hold its model's parameter count (validateModel checks).

#include <Eigen/Core>

#include <optional>

#include "colmap/ColmapModel.h"
#include "tessera/ibr/Lens.h"

namespace tessera::colmap {

// Normalized (undistorted) camera coordinates -> pixel, through the model's distortion.
Eigen::Vector2d projectNormalized(const Camera& camera, const Eigen::Vector2d& normalized);

// A camera-frame point -> pixel; nullopt when it is not in front of the camera (z <= 0).
std::optional<Eigen::Vector2d> projectCameraPoint(const Camera& camera,
                                                  const Eigen::Vector3d& pointInCamera);

// Pixel -> undistorted normalized coordinates, inverting the distortion by Newton iteration.
// nullopt when the iteration does not converge (a pixel outside the model's valid domain).
std::optional<Eigen::Vector2d> unprojectPixel(const Camera& camera, const Eigen::Vector2d& pixel);

// The camera's distortion (its model and the parameters after the pinhole part).
ibr::Lens lensOf(const Camera& camera);

// The distortion alone, on normalized coordinates (identity for the pinhole models).
Eigen::Vector2d distortNormalized(const Camera& camera, const Eigen::Vector2d& normalized);

struct PinholeIntrinsics {
    double fx = 0;
    double fy = 0;
    double cx = 0;
    double cy = 0;
    bool exact = false;  // true for SIMPLE_PINHOLE / PINHOLE: the model is this pinhole
};

// The focal lengths and principal point of a model (for distorted models, the pinhole part
// without the distortion).
PinholeIntrinsics pinholeIntrinsics(const Camera& camera);

// True for models without distortion parameters.
bool isPinholeModel(CameraModel model);

}  // namespace tessera::colmap
