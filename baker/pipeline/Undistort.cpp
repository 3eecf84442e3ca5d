#include "pipeline/Undistort.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "colmap/CameraModels.h"

namespace tessera::baker {

Status checkSupported(const colmap::Camera& camera) {
    if (static_cast<int>(camera.params.size()) != colmap::cameraModelParamCount(camera.model))
        return makeError("camera {}: model {} needs {} parameters, has {}", camera.id,
                         colmap::cameraModelName(camera.model),
                         colmap::cameraModelParamCount(camera.model), camera.params.size());
    if (camera.width == 0 || camera.height == 0 || camera.width > 65536 || camera.height > 65536)
        return makeError("camera {}: unusable image size {}x{}", camera.id, camera.width,
                         camera.height);
    const colmap::PinholeIntrinsics k = colmap::pinholeIntrinsics(camera);
    if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0 && k.fy > 0 &&
          std::isfinite(k.cx) && std::isfinite(k.cy)))
        return makeError("camera {}: focal length and principal point must be finite and "
                         "positive", camera.id);
    for (double p : camera.params)
        if (!std::isfinite(p)) return makeError("camera {}: non-finite parameter", camera.id);
    return {};
}

ibr::Intrinsics undistortedIntrinsics(const colmap::Camera& camera) {
    const colmap::PinholeIntrinsics k = colmap::pinholeIntrinsics(camera);
    return ibr::Intrinsics{k.fx, k.fy, k.cx, k.cy, static_cast<int>(camera.width),
                           static_cast<int>(camera.height)};
}

Result<cv::Mat> undistortImage(const cv::Mat& image, const colmap::Camera& camera) {
    if (colmap::isPinholeModel(camera.model)) return image.clone();
    // For every pixel of the pinhole output: its normalised ray, through the model's
    // distortion, gives where to sample the input. Pixel centres are at +0.5 (COLMAP),
    // OpenCV's remap samples at integer coordinates: shift by 0.5.
    const ibr::Intrinsics k = undistortedIntrinsics(camera);
    cv::Mat mapX(image.rows, image.cols, CV_32F), mapY(image.rows, image.cols, CV_32F);
    for (int y = 0; y < image.rows; ++y) {
        float* mx = mapX.ptr<float>(y);
        float* my = mapY.ptr<float>(y);
        for (int x = 0; x < image.cols; ++x) {
            const Eigen::Vector2d n((x + 0.5 - k.cx) / k.fx, (y + 0.5 - k.cy) / k.fy);
            const Eigen::Vector2d p = colmap::projectNormalized(camera, n);
            mx[x] = static_cast<float>(p.x() - 0.5);
            my[x] = static_cast<float>(p.y() - 0.5);
        }
    }
    cv::Mat out;
    cv::remap(image, out, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    return out;
}

Eigen::Vector2d undistortPoint(const Eigen::Vector2d& pixel, const colmap::Camera& camera) {
    if (colmap::isPinholeModel(camera.model)) return pixel;
    const ibr::Intrinsics k = undistortedIntrinsics(camera);
    auto n = colmap::unprojectPixel(camera, pixel);
    if (!n) return Eigen::Vector2d(-1e9, -1e9);  // outside the model's domain: dropped later
    return Eigen::Vector2d(n->x() * k.fx + k.cx, n->y() * k.fy + k.cy);
}

}  // namespace tessera::baker
