#include "LensResample.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tessera::app {

std::optional<LensResample> LensResample::create(const renderer::TestCamera& test) {
    const ibr::Intrinsics& photo = test.photo;
    const auto frame = ibr::undistortedFrame(test.lens, photo);
    if (!frame) return std::nullopt;
    // The outer box, to whole pixels: every photo pixel lands inside the render.
    const double left = std::floor(frame->outer.min().x()), top = std::floor(frame->outer.min().y());
    const int width = static_cast<int>(std::ceil(frame->outer.max().x()) - left);
    const int height = static_cast<int>(std::ceil(frame->outer.max().y()) - top);
    // A lens that maps the photo far beyond its own size (a fisheye's wide field) would need
    // a render larger than the GPU's images: not resampled.
    if (width < 1 || height < 1 || width > 4 * photo.width || height > 4 * photo.height) return std::nullopt;
    LensResample out;
    const ibr::Intrinsics k{photo.fx, photo.fy, photo.cx - left, photo.cy - top, width, height};
    out.m_camera = ibr::Camera(k, test.camera.rotation(), test.camera.translation());
    out.m_width = photo.width;
    out.m_height = photo.height;
    const size_t n = static_cast<size_t>(photo.width) * static_cast<size_t>(photo.height);
    out.m_x.resize(n);
    out.m_y.resize(n);
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            // Pixel centres at +0.5 (ibr::Camera): the render's texel (i, j) has its centre there.
            const Eigen::Vector2d d((x + 0.5 - photo.cx) / photo.fx, (y + 0.5 - photo.cy) / photo.fy);
            const auto u = test.lens.undistort(d);
            const Eigen::Vector2d at = u ? Eigen::Vector2d(k.fx * u->x() + k.cx, k.fy * u->y() + k.cy)
                                         : Eigen::Vector2d(x + 0.5 - left, y + 0.5 - top);
            const size_t i = static_cast<size_t>(y) * static_cast<size_t>(photo.width) + static_cast<size_t>(x);
            out.m_x[i] = static_cast<float>(at.x() - 0.5);
            out.m_y[i] = static_cast<float>(at.y() - 0.5);
        }
    return out;
}

namespace {

// Catmull-Rom weights of the four taps around a sample at fraction t past the second.
std::array<float, 4> cubicWeights(float t) {
    const float t2 = t * t, t3 = t2 * t;
    return {0.5f * (-t3 + 2 * t2 - t), 0.5f * (3 * t3 - 5 * t2 + 2), 0.5f * (-3 * t3 + 4 * t2 + t), 0.5f * (t3 - t2)};
}

}  // namespace

// Bicubic (Catmull-Rom): a bilinear resampling would blur the render on top of what the
// input photos' own undistortion blurred, and the photo is compared pixel for pixel.
eval::Image LensResample::toPhoto(const eval::Image& render) const {
    eval::Image out(m_width, m_height);
    if (render.empty()) return out;
    const int maxX = render.width - 1, maxY = render.height - 1;
    for (int y = 0; y < m_height; ++y)
        for (int x = 0; x < m_width; ++x) {
            const size_t i = static_cast<size_t>(y) * static_cast<size_t>(m_width) + static_cast<size_t>(x);
            const float fx = std::clamp(m_x[i], 0.0f, float(maxX)), fy = std::clamp(m_y[i], 0.0f, float(maxY));
            const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
            const std::array<float, 4> wx = cubicWeights(fx - float(x0)), wy = cubicWeights(fy - float(y0));
            std::array<float, 4> sum{};
            for (int j = 0; j < 4; ++j) {
                const int sy = std::clamp(y0 - 1 + j, 0, maxY);
                for (int k = 0; k < 4; ++k) {
                    const uint8_t* p = render.at(std::clamp(x0 - 1 + k, 0, maxX), sy);
                    const float w = wx[size_t(k)] * wy[size_t(j)];
                    for (int c = 0; c < 4; ++c) sum[size_t(c)] += w * p[c];
                }
            }
            uint8_t* o = out.at(x, y);
            for (int c = 0; c < 4; ++c) o[c] = static_cast<uint8_t>(std::clamp(std::lround(sum[size_t(c)]), 0L, 255L));
        }
    return out;
}

}  // namespace tessera::app
