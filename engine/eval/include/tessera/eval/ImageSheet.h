#pragma once
// One held-out view's sheet in the --eval report: captioned tiles (ground truth, each
// mode, the label-tinted selective render, the error heat map) in a grid under a title.

#include <string>
#include <vector>

#include "tessera/eval/Image.h"

namespace tessera::eval {

struct Tile {
    std::string caption;  // one or more lines ("selective\n24.10 dB 0.812")
    Image image;
};

// Tiles wider than maxTileWidth are shrunk (box filter); `columns` tiles per row.
Image composeSheet(const std::string& title, const std::vector<Tile>& tiles, int columns = 4,
                   int maxTileWidth = 480);

// A colour bar of heatColour() with its scale, to sit in a sheet as a tile.
Image heatLegend(int width, int height);

}  // namespace tessera::eval
