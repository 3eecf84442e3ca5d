#include "tessera/eval/Canvas.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace tessera::eval {
namespace {

// stb_easy_font's vertex: x, y, z, colour; four per quad.
struct FontVertex {
    float x, y, z;
    unsigned char colour[4];
};

}  // namespace

Canvas::Canvas(int width, int height, Rgba background) : m_image(width, height, background) {}

void Canvas::fillRect(int x, int y, int w, int h, Rgba c) {
    const int x0 = std::max(0, x), y0 = std::max(0, y);
    const int x1 = std::min(m_image.width, x + w), y1 = std::min(m_image.height, y + h);
    for (int py = y0; py < y1; ++py)
        for (int px = x0; px < x1; ++px) {
            uint8_t* p = m_image.at(px, py);
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = c.a;
        }
}

void Canvas::strokeRect(int x, int y, int w, int h, Rgba c, int t) {
    fillRect(x, y, w, t, c);
    fillRect(x, y + h - t, w, t, c);
    fillRect(x, y, t, h, c);
    fillRect(x + w - t, y, t, h, c);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgba c, int thickness) {
    // Square stamps along the segment, one per pixel of its longer extent.
    const int steps =
        std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))));
    const int half = thickness / 2;
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * t));
        const int y = static_cast<int>(std::lround(y0 + (y1 - y0) * t));
        fillRect(x - half, y - half, thickness, thickness, c);
    }
}

void Canvas::dot(double x, double y, int radius, Rgba c) {
    const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (dx * dx + dy * dy <= radius * radius) fillRect(cx + dx, cy + dy, 1, 1, c);
}

void Canvas::paste(const Image& image, int x, int y) {
    for (int py = 0; py < image.height; ++py) {
        const int ty = y + py;
        if (ty < 0 || ty >= m_image.height) continue;
        for (int px = 0; px < image.width; ++px) {
            const int tx = x + px;
            if (tx < 0 || tx >= m_image.width) continue;
            std::copy_n(image.at(px, py), 4, m_image.at(tx, ty));
        }
    }
}

void Canvas::text(int x, int y, std::string_view text, Rgba c, int scale) {
    std::string copy(text);  // stb_easy_font takes a mutable, NUL-terminated string
    std::vector<FontVertex> quads(copy.size() * 80 + 4);  // ~270 bytes a character, 16 each
    const int count = stb_easy_font_print(0, 0, copy.data(), nullptr, quads.data(),
                                          static_cast<int>(quads.size() * sizeof(FontVertex)));
    for (int q = 0; q < count; ++q) {
        const FontVertex& a = quads[static_cast<size_t>(q) * 4];
        const FontVertex& b = quads[static_cast<size_t>(q) * 4 + 2];  // the opposite corner
        const int qx0 =
            static_cast<int>(std::lround(std::min(a.x, b.x) * static_cast<float>(scale)));
        const int qy0 =
            static_cast<int>(std::lround(std::min(a.y, b.y) * static_cast<float>(scale)));
        const int qx1 =
            static_cast<int>(std::lround(std::max(a.x, b.x) * static_cast<float>(scale)));
        const int qy1 =
            static_cast<int>(std::lround(std::max(a.y, b.y) * static_cast<float>(scale)));
        fillRect(x + qx0, y + qy0, qx1 - qx0, qy1 - qy0, c);
    }
}

int Canvas::textWidth(std::string_view text, int scale) {
    std::string copy(text);
    return stb_easy_font_width(copy.data()) * scale;
}

int Canvas::textHeight(int scale) {
    return 12 * scale;
}  // a line of stb_easy_font

Image shrinkToWidth(const Image& image, int maxWidth) {
    if (image.width <= maxWidth || maxWidth < 1) return image;
    const int f = (image.width + maxWidth - 1) / maxWidth;
    Image out(image.width / f, image.height / f);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int dy = 0; dy < f; ++dy)
                    for (int dx = 0; dx < f; ++dx) sum += image.at(x * f + dx, y * f + dy)[c];
                out.at(x, y)[c] = static_cast<uint8_t>((sum + f * f / 2) / (f * f));
            }
    return out;
}

}  // namespace tessera::eval
