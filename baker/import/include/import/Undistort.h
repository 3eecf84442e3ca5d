#pragma once
// Undistortion of COLMAP camera models to pinhole: every baked image is pinhole, keeping its
// size, focal lengths and principal point; the model's distortion is removed by remapping.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "colmap/ColmapModel.h"
#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"

namespace tessera::baker {

// An error for cameras the baker cannot undistort (a parameter count that does not match,
// non-finite or non-positive focal length, zero size).
Status checkSupported(const colmap::Camera& camera);

// The pinhole intrinsics of the undistorted image: the model's focal lengths, and the part
// of the photo's frame whose every pixel sees into the photo (all of it for the pinhole
// models; cut where the lens pulls the photo's edges inwards, so that the undistorted image
// has no border of black that is not the scene). Walks the photo's border: compute it once
// per camera.
ibr::Intrinsics undistortedIntrinsics(const colmap::Camera& camera);

// The image with the model's distortion removed (a copy for pinhole models).
Result<cv::Mat> undistortImage(const cv::Mat& image, const colmap::Camera& camera);

// A distorted pixel position -> its position in the undistorted image of intrinsics
// `undistorted` (undistortedIntrinsics(camera)).
Eigen::Vector2d undistortPoint(const Eigen::Vector2d& pixel, const colmap::Camera& camera,
                               const ibr::Intrinsics& undistorted);

}  // namespace tessera::baker
