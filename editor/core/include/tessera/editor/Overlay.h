#pragma once
// The label-map overlay on an input view: each superpixel tinted by a colour (its label, as
// in the paper's Figure 4 and the renderer's label tint, or one of the alternative overlays),
// blended over the input image, with the superpixel boundaries drawn. Pure CPU, RGBA8.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "tessera/format/LabelColours.h"
#include "tessera/format/PackageTypes.h"

namespace tessera::editor {

using Rgb = std::array<uint8_t, 3>;

// FPLAN dark red, PLAN medium red, SWARP blue: the renderer's label tint in 8 bits.
inline constexpr std::array<Rgb, format::kLabelCount> kLabelColours = format::kLabelColoursRgb8;
inline constexpr Rgb kBoundaryColour{255, 255, 255};
inline constexpr Rgb kHighlightColour{255, 230, 0};

Rgb labelColour(format::RenderLabel label);

enum class OverlayKind : uint8_t {
    Labels = 0,          // the label colour
    RealSamples = 1,     // number of real depth samples: black (0) .. yellow (>= 32)
    SyntheticDepth = 2,  // green where the depth was synthesised, grey elsewhere
    Plannable = 3,       // green where a plane was fitted (PLAN possible), grey elsewhere
    Margin = 4,          // best minus second-best log-posterior: red (0, a close call) .. green (>= 10)
};
inline constexpr int kOverlayKindCount = 5;
const char* overlayName(OverlayKind kind);

// Black -> red -> yellow as t goes 0 -> 1 (clamped).
Rgb heatColour(double t);
// The gap between the largest and second-largest log-posterior of a superpixel (>= 0).
double posteriorMargin(const format::SuperpixelRecord& record);

// The colour of one superpixel in an overlay; nothing when it is not tinted (its label is
// toggled off in the Labels overlay).
struct OverlaySettings {
    OverlayKind kind = OverlayKind::Labels;
    float opacity = 0.6f;  // tint weight over the image, 0..1
    std::array<bool, format::kLabelCount> showLabel{true, true, true, true};
    bool boundaries = true;
};
std::optional<Rgb> superpixelColour(const OverlaySettings& settings, format::RenderLabel label,
                                    const format::SuperpixelRecord& record);

// image: width*height RGBA8 (the input view); ids: its label map; colours: per superpixel
// (nothing: not tinted). highlight: superpixels drawn with kHighlightColour boundaries.
// A pixel is a boundary pixel when its right or lower neighbour has another id.
std::vector<uint8_t> composeOverlay(std::span<const uint8_t> image, const format::LabelMap& ids,
                                    std::span<const std::optional<Rgb>> colours, float opacity,
                                    bool boundaries, std::span<const uint32_t> highlight = {});

// One blended channel: round(image * (1 - opacity) + tint * opacity).
uint8_t blendChannel(uint8_t image, uint8_t tint, float opacity);

}  // namespace tessera::editor
