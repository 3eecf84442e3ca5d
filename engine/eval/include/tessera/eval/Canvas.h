#pragma once
// A small CPU raster for the report's plots and image sheets: filled rectangles, thick
// lines, images pasted in, and text. Text uses stb_easy_font (Debian's libstb-dev): an
// ASCII font built from rectangles, so it needs no font file and no GPU, and scales by
// whole pixels.

#include <string_view>

#include "tessera/eval/Image.h"

namespace tessera::eval {

class Canvas {
public:
    Canvas(int width, int height, Rgba background = {255, 255, 255, 255});

    // Everything clips to the canvas.
    void fillRect(int x, int y, int w, int h, Rgba colour);
    void strokeRect(int x, int y, int w, int h, Rgba colour, int thickness = 1);
    void line(double x0, double y0, double x1, double y1, Rgba colour, int thickness = 1);
    void dot(double x, double y, int radius, Rgba colour);
    void paste(const Image& image, int x, int y);
    // Top-left of the text at (x, y); scale multiplies the font's 1-pixel strokes.
    void text(int x, int y, std::string_view text, Rgba colour, int scale = 1);

    static int textWidth(std::string_view text, int scale = 1);
    static int textHeight(int scale = 1);

    const Image& image() const { return m_image; }
    Image release() { return std::move(m_image); }
    int width() const { return m_image.width; }
    int height() const { return m_image.height; }

private:
    Image m_image;
};

// A box-filtered copy no wider than maxWidth (whole-pixel factor, aspect kept); the image
// itself when it already fits.
Image shrinkToWidth(const Image& image, int maxWidth);

}  // namespace tessera::eval
