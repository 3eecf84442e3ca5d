#include "tessera/eval/Plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "tessera/eval/Canvas.h"
#include "tessera/eval/Statistics.h"

namespace tessera::eval {
namespace {

constexpr Rgba kInk{30, 30, 30, 255};
constexpr Rgba kGrid{225, 225, 225, 255};
constexpr int kFont = 2;  // text scale
constexpr int kLeft = 90, kRight = 30, kTop = 68, kBottom = 70;

// The plotting area and the y mapping shared by both kinds of plot.
struct Frame {
    int x0, y0, x1, y1;  // plotting area in pixels (y0 top)
    double lo, hi;       // y range
    double toY(double v) const { return y1 - (v - lo) / (hi - lo) * (y1 - y0); }
};

std::string tickLabel(double v, double step) {
    const int decimals =
        step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step))));
    return fmt::format("{:.{}f}", v, decimals);
}

// Range of the finite values, padded; a flat or empty range still gets a height.
std::pair<double, double> valueRange(const std::vector<const std::vector<double>*>& lists) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto* list : lists)
        for (double v : *list)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!std::isfinite(lo)) return {0, 1};
    if (hi - lo < 1e-9) return {lo - 1, hi + 1};
    const double pad = 0.08 * (hi - lo);
    return {lo - pad, hi + pad};
}

Frame drawAxes(Canvas& c, const std::string& title, const std::string& yLabel, double lo,
               double hi) {
    const std::vector<double> ticks = niceTicks(lo, hi);
    // The axis spans whole ticks so that every tick is labelled.
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
    lo = std::min(lo, ticks.front());
    hi = std::max(hi, ticks.back());
    Frame f{kLeft, kTop, c.width() - kRight, c.height() - kBottom, lo, hi};
    c.text((c.width() - Canvas::textWidth(title, kFont)) / 2, 8, title, kInk, kFont);
    c.text(8, kTop - 30, yLabel, kInk, kFont);
    for (double t : ticks) {
        if (t < lo - 1e-12 || t > hi + 1e-12) continue;
        const int y = static_cast<int>(std::lround(f.toY(t)));
        c.fillRect(f.x0, y, f.x1 - f.x0, 1, kGrid);
        c.fillRect(f.x0 - 6, y, 6, 1, kInk);
        const std::string label = tickLabel(t, step);
        c.text(f.x0 - 10 - Canvas::textWidth(label, kFont), y - Canvas::textHeight(kFont) / 3,
               label, kInk, kFont);
    }
    c.fillRect(f.x0, f.y0, 2, f.y1 - f.y0 + 1, kInk);
    c.fillRect(f.x0, f.y1, f.x1 - f.x0, 2, kInk);
    return f;
}

// Category labels under the x axis, centred on x; long labels are shortened to fit.
void categoryLabel(Canvas& c, const Frame& f, double x, double slot, std::string label) {
    const int maxWidth = std::max(12, static_cast<int>(slot) - 4);
    while (label.size() > 3 && Canvas::textWidth(label, kFont) > maxWidth)
        label = label.substr(0, label.size() - 3) + "..";
    const int w = Canvas::textWidth(label, kFont);
    c.fillRect(static_cast<int>(x), f.y1, 1, 7, kInk);
    c.text(static_cast<int>(x) - w / 2, f.y1 + 12, label, kInk, kFont);
}

void legend(Canvas& c, const Frame& f, const std::vector<Series>& series) {
    int width = 0;
    for (const Series& s : series) width += 40 + Canvas::textWidth(s.name, kFont) + 20;
    int x = std::max(f.x0, (c.width() - width) / 2);
    const int y = c.height() - 26;
    for (const Series& s : series) {
        c.fillRect(x, y + 4, 28, 10, s.colour);
        c.text(x + 36, y, s.name, kInk, kFont);
        x += 40 + Canvas::textWidth(s.name, kFont) + 20;
    }
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
    if (!(hi > lo)) hi = lo + 1;
    const double raw = (hi - lo) / std::max(1, target);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = power;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw) {
            step = m * power;
            break;
        }
    std::vector<double> ticks;
    for (double t = std::floor(lo / step) * step; t <= hi + step * 0.5 && ticks.size() < 100;
         t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    // The last tick reaches hi, the first is at most lo.
    if (ticks.back() < hi) ticks.push_back(ticks.back() + step);
    return ticks;
}

Rgba paletteColour(size_t index) {
    static constexpr Rgba kColours[] = {{214, 39, 40, 255},   {31, 119, 180, 255},
                                        {44, 160, 44, 255},   {255, 127, 14, 255},
                                        {148, 103, 189, 255}, {140, 86, 75, 255}};
    return kColours[index % std::size(kColours)];
}

Image renderLinePlot(const LinePlot& p) {
    Canvas c(p.width, p.height);
    std::vector<const std::vector<double>*> lists;
    for (const Series& s : p.series) lists.push_back(&s.values);
    const auto [lo, hi] = valueRange(lists);
    const Frame f = drawAxes(c, p.title, p.yLabel, lo, hi);
    const size_t n = std::max<size_t>(1, p.categories.size());
    const double slot = static_cast<double>(f.x1 - f.x0) / static_cast<double>(n);
    auto xOf = [&](size_t i) { return f.x0 + slot * (static_cast<double>(i) + 0.5); };
    for (size_t i = 0; i < p.categories.size(); ++i)
        categoryLabel(c, f, xOf(i), slot, p.categories[i]);
    for (const Series& s : p.series) {
        for (size_t i = 0; i + 1 < s.values.size(); ++i)
            if (std::isfinite(s.values[i]) && std::isfinite(s.values[i + 1]))
                c.line(xOf(i), f.toY(s.values[i]), xOf(i + 1), f.toY(s.values[i + 1]), s.colour, 3);
        for (size_t i = 0; i < s.values.size(); ++i)
            if (std::isfinite(s.values[i])) c.dot(xOf(i), f.toY(s.values[i]), 5, s.colour);
    }
    legend(c, f, p.series);
    return c.release();
}

Image renderBoxPlot(const BoxPlot& p) {
    Canvas c(p.width, p.height);
    std::vector<const std::vector<double>*> lists;
    for (const Series& s : p.groups) lists.push_back(&s.values);
    const auto [lo, hi] = valueRange(lists);
    const Frame f = drawAxes(c, p.title, p.yLabel, lo, hi);
    const size_t n = std::max<size_t>(1, p.groups.size());
    const double slot = static_cast<double>(f.x1 - f.x0) / static_cast<double>(n);
    for (size_t i = 0; i < p.groups.size(); ++i) {
        const Series& g = p.groups[i];
        const double x = f.x0 + slot * (static_cast<double>(i) + 0.5);
        categoryLabel(c, f, x, slot, g.name);
        std::vector<double> finite;
        for (double v : g.values)
            if (std::isfinite(v)) finite.push_back(v);
        if (finite.empty()) continue;
        const BoxSummary b = boxSummary(finite);
        const int half = static_cast<int>(std::min(60.0, slot * 0.3));
        const int xi = static_cast<int>(std::lround(x));
        const int top = static_cast<int>(std::lround(f.toY(b.q3)));
        const int bottom = static_cast<int>(std::lround(f.toY(b.q1)));
        c.line(x, f.toY(b.whiskerHigh), x, top, kInk, 2);
        c.line(x, bottom, x, f.toY(b.whiskerLow), kInk, 2);
        c.fillRect(xi - half / 2, static_cast<int>(std::lround(f.toY(b.whiskerHigh))), half, 2,
                   kInk);
        c.fillRect(xi - half / 2, static_cast<int>(std::lround(f.toY(b.whiskerLow))), half, 2,
                   kInk);
        Rgba light = g.colour;
        light.r = static_cast<uint8_t>((light.r + 255 * 2) / 3);
        light.g = static_cast<uint8_t>((light.g + 255 * 2) / 3);
        light.b = static_cast<uint8_t>((light.b + 255 * 2) / 3);
        c.fillRect(xi - half, top, 2 * half, std::max(2, bottom - top), light);
        c.strokeRect(xi - half, top, 2 * half, std::max(2, bottom - top), g.colour, 2);
        c.fillRect(xi - half, static_cast<int>(std::lround(f.toY(b.median))) - 1, 2 * half, 3,
                   g.colour);
        for (double v : finite)
            if (v < b.whiskerLow || v > b.whiskerHigh) c.dot(x, f.toY(v), 3, g.colour);
        // The median, above the box's top whisker (or its highest outlier).
        const int decimals = b.median >= 100 ? 0 : b.median >= 10 ? 1 : 2;
        const std::string label = fmt::format("{:.{}f}", b.median, decimals);
        const int labelY =
            static_cast<int>(std::lround(f.toY(b.max))) - Canvas::textHeight(kFont) - 6;
        c.text(xi - Canvas::textWidth(label, kFont) / 2,
               std::max(f.y0 - Canvas::textHeight(kFont), labelY), label, g.colour, kFont);
    }
    return c.release();
}

}  // namespace tessera::eval
