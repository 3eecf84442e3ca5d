#include "tessera/eval/Image.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tessera::eval {

Image::Image(int w, int h, Rgba fill) : width(w), height(h) {
    pixels.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    for (size_t i = 0; i < pixels.size(); i += 4) {
        pixels[i] = fill.r;
        pixels[i + 1] = fill.g;
        pixels[i + 2] = fill.b;
        pixels[i + 3] = fill.a;
    }
}

Image::Image(int w, int h, std::vector<uint8_t> rgba)
    : width(w), height(h), pixels(std::move(rgba)) {
    assert(pixels.size() == static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
}

namespace {

// Per output coordinate: the two source samples and the weight of the second.
struct Tap {
    int i0 = 0, i1 = 0;
    float w = 0;
};

std::vector<Tap> taps(int sourceSize, int size) {
    std::vector<Tap> out(static_cast<size_t>(size));
    const double ratio = double(sourceSize) / double(size);
    for (int i = 0; i < size; ++i) {
        const double s = std::clamp((i + 0.5) * ratio - 0.5, 0.0, double(sourceSize - 1));
        const int i0 = int(std::floor(s));
        out[size_t(i)] = {i0, std::min(i0 + 1, sourceSize - 1), float(s - i0)};
    }
    return out;
}

}  // namespace

Image resizeBilinear(const Image& source, int width, int height) {
    if (source.empty() || width <= 0 || height <= 0) return {};
    if (width == source.width && height == source.height) return source;
    Image out(width, height);
    const std::vector<Tap> xs = taps(source.width, width), ys = taps(source.height, height);
    for (int y = 0; y < height; ++y) {
        const Tap& ty = ys[size_t(y)];
        for (int x = 0; x < width; ++x) {
            const Tap& tx = xs[size_t(x)];
            const uint8_t* a = source.at(tx.i0, ty.i0);
            const uint8_t* b = source.at(tx.i1, ty.i0);
            const uint8_t* c = source.at(tx.i0, ty.i1);
            const uint8_t* d = source.at(tx.i1, ty.i1);
            uint8_t* o = out.at(x, y);
            for (int k = 0; k < 4; ++k) {
                const float top = a[k] + tx.w * float(b[k] - a[k]);
                const float bottom = c[k] + tx.w * float(d[k] - c[k]);
                o[k] = uint8_t(std::lround(std::clamp(top + ty.w * (bottom - top), 0.0f, 255.0f)));
            }
        }
    }
    return out;
}

}  // namespace tessera::eval
