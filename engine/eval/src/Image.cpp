#include "tessera/eval/Image.h"

#include <cassert>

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

}  // namespace tessera::eval
