#include "import/Undistort.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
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
    const int w = static_cast<int>(camera.width), h = static_cast<int>(camera.height);
    const ibr::Intrinsics full{k.fx, k.fy, k.cx, k.cy, w, h};
    if (colmap::isPinholeModel(camera.model)) return full;
    // The pixels that see into the photo: where the lens pulls the photo's edges inwards, a
    // frame of the photo's size would show the black of no photo, which the superpixels, the
    // layers and the blend would all take for the scene; where it pushes them outwards, the
    // photo's size would leave out what the photo sees beyond it. At most kMaxGrowth of the
    // photo's size on each side, for a lens whose frame runs far out (a fisheye's).
    constexpr double kMaxGrowth = 0.25;
    const auto frame = ibr::undistortedFrame(colmap::lensOf(camera), full);
    if (!frame) return full;
    const Eigen::AlignedBox2d& inner = frame->inner;
    const double left = std::max(-kMaxGrowth * w, std::ceil(inner.min().x() - 1e-6));
    const double top = std::max(-kMaxGrowth * h, std::ceil(inner.min().y() - 1e-6));
    const double right = std::min((1 + kMaxGrowth) * w, std::floor(inner.max().x() + 1e-6));
    const double bottom = std::min((1 + kMaxGrowth) * h, std::floor(inner.max().y() + 1e-6));
    if (right - left < 1 || bottom - top < 1) return full;
    return ibr::Intrinsics{k.fx, k.fy, k.cx - left, k.cy - top, static_cast<int>(right - left),
                           static_cast<int>(bottom - top)};
}

Result<cv::Mat> undistortImage(const cv::Mat& image, const colmap::Camera& camera) {
    if (colmap::isPinholeModel(camera.model)) return image.clone();
    // For every pixel of the pinhole output: its normalised ray, through the model's
    // distortion, gives where to sample the input. Pixel centres are at +0.5 (COLMAP),
    // OpenCV's remap samples at integer coordinates: shift by 0.5.
    const ibr::Intrinsics k = undistortedIntrinsics(camera);
    cv::Mat mapX(k.height, k.width, CV_32F), mapY(k.height, k.width, CV_32F);
    for (int y = 0; y < k.height; ++y) {
        float* mx = mapX.ptr<float>(y);
        float* my = mapY.ptr<float>(y);
        for (int x = 0; x < k.width; ++x) {
            const Eigen::Vector2d n((x + 0.5 - k.cx) / k.fx, (y + 0.5 - k.cy) / k.fy);
            const Eigen::Vector2d p = colmap::projectNormalized(camera, n);
            mx[x] = static_cast<float>(p.x() - 0.5);
            my[x] = static_cast<float>(p.y() - 0.5);
        }
    }
    cv::Mat out;
    cv::remap(image, out, mapX, mapY, cv::INTER_CUBIC, cv::BORDER_REPLICATE);
    return out;
}

Eigen::Vector2d undistortPoint(const Eigen::Vector2d& pixel, const colmap::Camera& camera,
                               const ibr::Intrinsics& undistorted) {
    if (colmap::isPinholeModel(camera.model)) return pixel;
    auto n = colmap::unprojectPixel(camera, pixel);
    if (!n) return Eigen::Vector2d(-1e9, -1e9);  // outside the model's domain: dropped later
    return Eigen::Vector2d(n->x() * undistorted.fx + undistorted.cx, n->y() * undistorted.fy + undistorted.cy);
}

}  // namespace tessera::baker
