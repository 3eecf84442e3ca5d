#pragma once
// An RGBA8 image held in memory: what the renderer reads back, what a photo decodes to and
// what the report's sheets and plots are drawn into. Rows top to bottom, tightly packed.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera::eval {

struct Rgba {
    uint8_t r = 0, g = 0, b = 0, a = 255;
};

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // width * height * 4

    Image() = default;
    Image(int w, int h, Rgba fill = {});
    Image(int w, int h, std::vector<uint8_t> rgba);

    bool empty() const { return width <= 0 || height <= 0; }
    uint8_t* at(int x, int y) { return &pixels[index(x, y)]; }
    const uint8_t* at(int x, int y) const { return &pixels[index(x, y)]; }

private:
    size_t index(int x, int y) const {
        return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
    }
};

// `source` resampled to width x height by bilinear filtering with clamped edges, pixel
// centres mapped onto pixel centres: what vkCmdBlitImage with VK_FILTER_LINEAR does when the
// window upscales a dynamic-resolution frame, so that --eval --render-scale scores what the
// window shows. Alpha is filtered like the colour.
Image resizeBilinear(const Image& source, int width, int height);

}  // namespace tessera::eval
