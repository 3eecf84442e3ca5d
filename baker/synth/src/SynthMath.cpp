#include "synth/SynthMath.h"

namespace tessera::synth {
namespace {

inline float latticeValue(int64_t ix, int64_t iy, uint64_t seed) {
    const uint64_t h =
        hashCombine(seed, hashCombine(static_cast<uint64_t>(ix), static_cast<uint64_t>(iy)));
    return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

inline float smooth(float t) {
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

float valueNoise2(float x, float y, uint64_t seed) {
    const float fx = std::floor(x), fy = std::floor(y);
    const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
    const float tx = smooth(x - fx), ty = smooth(y - fy);
    const float a = latticeValue(ix, iy, seed), b = latticeValue(ix + 1, iy, seed);
    const float c = latticeValue(ix, iy + 1, seed), d = latticeValue(ix + 1, iy + 1, seed);
    return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

float fbm2(float x, float y, uint64_t seed, int octaves) {
    float sum = 0, amplitude = 0.5f, norm = 0;
    for (int i = 0; i < octaves; ++i) {
        sum += amplitude * valueNoise2(x, y, seed + static_cast<uint64_t>(i));
        norm += amplitude;
        x *= 2.03f;
        y *= 2.03f;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

}  // namespace tessera::synth
