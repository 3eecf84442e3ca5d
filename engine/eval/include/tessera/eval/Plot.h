#pragma once
// PNG-ready plots drawn on the CPU (Canvas): a line plot of a value per category (PSNR per
// held-out view and mode) and a box plot of sample distributions (frame times per mode).
// Axes, "nice" ticks with labels, a title and a legend; non-finite values are left out.

#include <string>
#include <vector>

#include "tessera/eval/Image.h"

namespace tessera::eval {

struct Series {
    std::string name;
    Rgba colour;
    std::vector<double> values;  // one per category (line plot) or the samples (box plot)
};

struct LinePlot {
    std::string title;
    std::string yLabel;                   // e.g. "PSNR (dB)"
    std::vector<std::string> categories;  // x axis labels
    std::vector<Series> series;
    int width = 900, height = 480;
};

struct BoxPlot {
    std::string title;
    std::string yLabel;
    std::vector<Series> groups;  // one box per group, in order
    int width = 720, height = 480;
};

Image renderLinePlot(const LinePlot& plot);
Image renderBoxPlot(const BoxPlot& plot);

// About `target` round tick values (1, 2 or 5 times a power of ten apart) covering [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int target = 6);

// Distinct colours for series 0, 1, ... (cycled).
Rgba paletteColour(size_t index);

}  // namespace tessera::eval
