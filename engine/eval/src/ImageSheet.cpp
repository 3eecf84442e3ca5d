#include "tessera/eval/ImageSheet.h"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tessera/eval/Canvas.h"
#include "tessera/eval/ImageMetrics.h"

namespace tessera::eval {
namespace {

constexpr Rgba kInk{30, 30, 30, 255};
constexpr int kGap = 8, kFont = 2;

// The caption's lines, each shortened to `width` pixels at `scale`.
std::vector<std::string> captionLines(const std::string& caption, int width, int scale) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start <= caption.size()) {
        const size_t end = std::min(caption.find('\n', start), caption.size());
        std::string line = caption.substr(start, end - start);
        while (!line.empty() && Canvas::textWidth(line, scale) > width) line.pop_back();
        lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

}  // namespace

Image composeSheet(const std::string& title, const std::vector<Tile>& tiles, int columns,
                   int maxTileWidth) {
    std::vector<Image> shrunk;
    int tileW = 1, tileH = 1;
    size_t captionRows = 1;
    for (const Tile& t : tiles) {
        shrunk.push_back(shrinkToWidth(t.image, maxTileWidth));
        tileW = std::max(tileW, shrunk.back().width);
        tileH = std::max(tileH, shrunk.back().height);
        captionRows = std::max(captionRows, captionLines(t.caption, 1 << 20, 1).size());
    }
    // Captions in the large font when every line fits its tile, else the small one.
    int scale = kFont;
    for (const Tile& t : tiles)
        for (const std::string& line : captionLines(t.caption, 1 << 20, 1))
            if (Canvas::textWidth(line, kFont) > tileW) scale = 1;
    columns = std::max(1, std::min(columns, static_cast<int>(tiles.size())));
    const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
    const int lineH = Canvas::textHeight(scale);
    const int captionH = static_cast<int>(captionRows) * lineH + 4;
    const int titleH = Canvas::textHeight(kFont) + 16;
    Canvas c(kGap + columns * (tileW + kGap), titleH + rows * (captionH + tileH + kGap));
    c.text(kGap, 8, title, kInk, kFont);
    for (size_t i = 0; i < tiles.size(); ++i) {
        const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
        const int x = kGap + col * (tileW + kGap);
        const int y = titleH + row * (captionH + tileH + kGap);
        const std::vector<std::string> lines = captionLines(tiles[i].caption, tileW, scale);
        for (size_t l = 0; l < lines.size(); ++l)
            c.text(x, y + static_cast<int>(l) * lineH, lines[l], kInk, scale);
        c.paste(shrunk[i], x, y + captionH);
    }
    return c.release();
}

Image heatLegend(int width, int height) {
    Canvas c(width, height);
    const int barX = 10, barW = std::max(1, width - 20), barY = height / 3,
              barH = std::max(4, height / 6);
    for (int x = 0; x < barW; ++x)
        c.fillRect(barX + x, barY, 1, barH, heatColour(static_cast<double>(x) / barW));
    c.text(barX, barY - Canvas::textHeight(kFont) - 4, "mean RGB error", kInk, kFont);
    const std::string high = fmt::format("{:.0f}+", kHeatMapMaxError);
    c.text(barX, barY + barH + 6, "0", kInk, kFont);
    c.text(barX + barW - Canvas::textWidth(high, kFont), barY + barH + 6, high, kInk, kFont);
    return c.release();
}

}  // namespace tessera::eval
