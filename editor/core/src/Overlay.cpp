#include "tessera/editor/Overlay.h"

#include <algorithm>
#include <cmath>

namespace tessera::editor {

Rgb labelColour(format::RenderLabel label) {
    const auto i = static_cast<size_t>(label);
    return i < kLabelColours.size() ? kLabelColours[i] : Rgb{255, 0, 255};
}

const char* overlayName(OverlayKind kind) {
    switch (kind) {
        case OverlayKind::Labels: return "labels";
        case OverlayKind::RealSamples: return "real samples";
        case OverlayKind::SyntheticDepth: return "synthetic depth";
        case OverlayKind::Plannable: return "PLAN-able";
        case OverlayKind::Margin: return "posterior margin";
    }
    return "?";
}

Rgb heatColour(double t) {
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    const auto byte = [](double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return {byte(2 * t), byte(2 * t - 1), 0};
}

double posteriorMargin(const format::SuperpixelRecord& record) {
    std::array<double, format::kLabelCount> p{};
    for (size_t l = 0; l < p.size(); ++l) p[l] = record.likelihood[l].logPosterior;
    std::sort(p.begin(), p.end(), std::greater<>());
    const double margin = p[0] - p[1];
    return std::isfinite(margin) ? margin : 0.0;
}

std::optional<Rgb> superpixelColour(const OverlaySettings& s, format::RenderLabel label,
                                    const format::SuperpixelRecord& r) {
    constexpr Rgb kYes{40, 200, 60}, kNo{110, 110, 110};
    switch (s.kind) {
        case OverlayKind::Labels: {
            const auto i = static_cast<size_t>(label);
            if (i >= s.showLabel.size() || !s.showLabel[i]) return std::nullopt;
            return labelColour(label);
        }
        case OverlayKind::RealSamples: return heatColour(double(r.realSamples) / 32.0);
        case OverlayKind::SyntheticDepth: return (r.flags & format::kSuperpixelSyntheticDepth) ? kYes : kNo;
        case OverlayKind::Plannable: return (r.flags & format::kSuperpixelHasPlane) ? kYes : kNo;
        case OverlayKind::Margin: {
            const double t = std::clamp(posteriorMargin(r) / 10.0, 0.0, 1.0);
            return Rgb{static_cast<uint8_t>(std::lround(255 * (1 - t))), static_cast<uint8_t>(std::lround(255 * t)), 0};
        }
    }
    return std::nullopt;
}

uint8_t blendChannel(uint8_t image, uint8_t tint, float opacity) {
    const float a = std::clamp(opacity, 0.0f, 1.0f);
    return static_cast<uint8_t>(std::lround(float(image) * (1 - a) + float(tint) * a));
}

std::vector<uint8_t> composeOverlay(std::span<const uint8_t> image, const format::LabelMap& ids,
                                    std::span<const std::optional<Rgb>> colours, float opacity,
                                    bool boundaries, std::span<const uint32_t> highlight) {
    const size_t w = ids.width, h = ids.height;
    std::vector<uint8_t> out(w * h * 4, 0);
    std::vector<uint8_t> highlighted(colours.size(), 0);
    for (uint32_t id : highlight)
        if (id < highlighted.size()) highlighted[id] = 1;
    for (size_t y = 0; y < h; ++y) {
        for (size_t x = 0; x < w; ++x) {
            const size_t i = y * w + x;
            const uint32_t id = ids.ids[i];
            const uint8_t* src = image.size() >= (i + 1) * 4 ? &image[i * 4] : nullptr;
            uint8_t* dst = &out[i * 4];
            for (int c = 0; c < 3; ++c) dst[c] = src ? src[c] : 0;
            dst[3] = 255;
            const bool edge = (x + 1 < w && ids.ids[i + 1] != id) || (y + 1 < h && ids.ids[i + w] != id);
            const bool lit = id < highlighted.size() && highlighted[id];
            if (edge && (boundaries || lit)) {
                const Rgb& b = lit ? kHighlightColour : kBoundaryColour;
                for (int c = 0; c < 3; ++c) dst[c] = b[size_t(c)];
                continue;
            }
            if (id < colours.size() && colours[id])
                for (int c = 0; c < 3; ++c) dst[c] = blendChannel(dst[c], (*colours[id])[size_t(c)], opacity);
        }
    }
    return out;
}

}  // namespace tessera::editor
