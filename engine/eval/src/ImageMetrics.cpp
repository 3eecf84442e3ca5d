#include "tessera/eval/ImageMetrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tessera::eval {
namespace {

Status checkSameSize(const Image& a, const Image& b) {
    if (a.empty() || b.empty()) return makeError("image metrics: empty image");
    if (a.width != b.width || a.height != b.height)
        return makeError("image metrics: sizes differ ({}x{} and {}x{})", a.width, a.height,
                         b.width, b.height);
    return {};
}

// OpenCV's BORDER_REFLECT_101 (gfedcb|abcdefgh|gfedcba), repeated for windows wider than
// the image, as cv::borderInterpolate does.
int reflect101(int p, int len) {
    if (len == 1) return 0;
    while (p < 0 || p >= len) p = p < 0 ? -p : 2 * (len - 1) - p;
    return p;
}

constexpr int kRadius = 5;  // 11x11 window
constexpr double kSigma = 1.5;

std::array<double, 2 * kRadius + 1> gaussianKernel() {
    std::array<double, 2 * kRadius + 1> k{};
    double sum = 0;
    for (int i = -kRadius; i <= kRadius; ++i) {
        k[static_cast<size_t>(i + kRadius)] = std::exp(-0.5 * i * i / (kSigma * kSigma));
        sum += k[static_cast<size_t>(i + kRadius)];
    }
    for (double& v : k) v /= sum;
    return k;
}

// A single-channel plane of doubles.
struct Plane {
    int w = 0, h = 0;
    std::vector<double> v;
    double& at(int x, int y) {
        return v[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
    }
    double at(int x, int y) const {
        return v[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
    }
};

Plane makePlane(int w, int h) {
    return {w, h, std::vector<double>(static_cast<size_t>(w) * static_cast<size_t>(h))};
}

// Separable Gaussian blur, rows then columns, borders reflected.
Plane blur(const Plane& in) {
    static const auto kernel = gaussianKernel();
    Plane rows = makePlane(in.w, in.h), out = makePlane(in.w, in.h);
    for (int y = 0; y < in.h; ++y)
        for (int x = 0; x < in.w; ++x) {
            double s = 0;
            for (int i = -kRadius; i <= kRadius; ++i)
                s += kernel[static_cast<size_t>(i + kRadius)] * in.at(reflect101(x + i, in.w), y);
            rows.at(x, y) = s;
        }
    for (int y = 0; y < in.h; ++y)
        for (int x = 0; x < in.w; ++x) {
            double s = 0;
            for (int i = -kRadius; i <= kRadius; ++i)
                s += kernel[static_cast<size_t>(i + kRadius)] * rows.at(x, reflect101(y + i, in.h));
            out.at(x, y) = s;
        }
    return out;
}

double channelSsim(const Image& a, const Image& b, int channel) {
    const int w = a.width, h = a.height;
    Plane x = makePlane(w, h), y = makePlane(w, h), xx = makePlane(w, h), yy = makePlane(w, h),
          xy = makePlane(w, h);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            const double p = a.at(c, r)[channel], q = b.at(c, r)[channel];
            x.at(c, r) = p;
            y.at(c, r) = q;
            xx.at(c, r) = p * p;
            yy.at(c, r) = q * q;
            xy.at(c, r) = p * q;
        }
    const Plane mx = blur(x), my = blur(y), mxx = blur(xx), myy = blur(yy), mxy = blur(xy);
    constexpr double kC1 = (0.01 * 255) * (0.01 * 255), kC2 = (0.03 * 255) * (0.03 * 255);
    double sum = 0;
    for (size_t i = 0; i < mx.v.size(); ++i) {
        const double m1 = mx.v[i], m2 = my.v[i];
        const double s1 = mxx.v[i] - m1 * m1, s2 = myy.v[i] - m2 * m2, s12 = mxy.v[i] - m1 * m2;
        sum +=
            ((2 * m1 * m2 + kC1) * (2 * s12 + kC2)) / ((m1 * m1 + m2 * m2 + kC1) * (s1 + s2 + kC2));
    }
    return sum / static_cast<double>(mx.v.size());
}

}  // namespace

Result<double> psnr(const Image& a, const Image& b) {
    TESSERA_CHECK(checkSameSize(a, b));
    double se = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(a.pixels[i + c]) - double(b.pixels[i + c]);
            se += d * d;
        }
    const double mse = se / (3.0 * static_cast<double>(a.width) * static_cast<double>(a.height));
    if (mse == 0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

Result<double> ssim(const Image& a, const Image& b) {
    TESSERA_CHECK(checkSameSize(a, b));
    return (channelSsim(a, b, 0) + channelSsim(a, b, 1) + channelSsim(a, b, 2)) / 3.0;
}

Rgba heatColour(double t) {
    // Piecewise linear through black, purple, red, yellow, white.
    static constexpr std::array<std::array<double, 3>, 5> kStops{
        {{0, 0, 0}, {110, 20, 140}, {220, 40, 30}, {250, 210, 40}, {255, 255, 255}}};
    t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
    const size_t i = std::min(static_cast<size_t>(t), kStops.size() - 2);
    const double f = t - static_cast<double>(i);
    auto mix = [&](size_t c) {
        return static_cast<uint8_t>(std::lround(kStops[i][c] * (1 - f) + kStops[i + 1][c] * f));
    };
    return {mix(0), mix(1), mix(2), 255};
}

Result<Image> errorHeatMap(const Image& a, const Image& b) {
    TESSERA_CHECK(checkSameSize(a, b));
    Image out(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t* p = a.at(x, y);
            const uint8_t* q = b.at(x, y);
            const double e =
                (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2])) / 3.0;
            const Rgba c = heatColour(e / kHeatMapMaxError);
            uint8_t* o = out.at(x, y);
            o[0] = c.r;
            o[1] = c.g;
            o[2] = c.b;
            o[3] = 255;
        }
    return out;
}

}  // namespace tessera::eval
