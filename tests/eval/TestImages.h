#pragma once
// Deterministic test images for the metric tests: smooth gradients with texture, and
// copies of them distorted by noise, blur or an offset.

#include <cstdint>
#include <random>

#include "tessera/eval/Image.h"

namespace tessera::eval::test {

inline Image texturedImage(int w, int h, uint32_t seed) {
    Image img(w, h);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> noise(-20, 20);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint8_t* p = img.at(x, y);
            const int checker = ((x / 7 + y / 5) % 2) * 60;
            p[0] = static_cast<uint8_t>(
                std::clamp(40 + 150 * x / std::max(1, w - 1) + noise(rng), 0, 255));
            p[1] = static_cast<uint8_t>(
                std::clamp(30 + checker + 100 * y / std::max(1, h - 1) + noise(rng), 0, 255));
            p[2] = static_cast<uint8_t>(std::clamp(200 - checker + noise(rng), 0, 255));
            p[3] = 255;
        }
    return img;
}

inline Image addNoise(const Image& in, int amplitude, uint32_t seed) {
    Image out = in;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> noise(-amplitude, amplitude);
    for (size_t i = 0; i < out.pixels.size(); ++i)
        if (i % 4 != 3)
            out.pixels[i] =
                static_cast<uint8_t>(std::clamp(int(out.pixels[i]) + noise(rng), 0, 255));
    return out;
}

inline Image boxBlur(const Image& in) {
    Image out = in;
    for (int y = 1; y + 1 < in.height; ++y)
        for (int x = 1; x + 1 < in.width; ++x)
            for (int c = 0; c < 3; ++c) {
                int s = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) s += in.at(x + dx, y + dy)[c];
                out.at(x, y)[c] = static_cast<uint8_t>(s / 9);
            }
    return out;
}

}  // namespace tessera::eval::test
