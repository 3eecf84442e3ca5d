#pragma once
// The seam fill (RenderSettings::seamFill): which superpixel, besides its owner, may draw each
// pixel of a view. Neighbouring superpixels of a view are drawn with their own surfaces, and
// where those part in the novel view a crack opens between them that the layer leaves empty
// (and the blend fills from other views or the hole fill). So each superpixel also draws a
// fringe: the pixels of its neighbours within kSeamFillRadius of its outline, at its own
// surface, in the same draw: the frame costs about what it did (the label map holds two ids
// per pixel, one load). Per pixel one neighbour at most, the nearest (a partition), and only a
// neighbour that lies no nearer than the pixel's owner (their depths in the view's camera):
// a fringe is at its superpixel's depth, not behind the layer's own surfaces, and a
// foreground superpixel's fringe over a farther neighbour would fatten it at every depth
// edge. Pixels of superpixels without depth (never drawn) may go to any drawn neighbour:
// they are holes of the view, which the fringe covers. In the blend a fringe fragment
// weighs with half its superpixel's confidence (kSeamFillConfidence): it stands in for a
// pixel its view does not draw.

#include <cstdint>
#include <span>
#include <vector>

namespace tessera::frame {

inline constexpr int kSeamFillRadius = 2;  // source pixels beyond the outline
// A neighbour may be nearer than the pixel's owner by this fraction of the owner's depth.
inline constexpr double kSeamFillDepthTolerance = 0.0;
inline constexpr double kSeamFillConfidence = 0.5;  // factor on a fringe fragment's confidence
inline constexpr uint32_t kNoSeamOwner = 0xffffffffu;

// Per pixel (row-major, width * height) the superpixel whose fringe holds it, or
// kNoSeamOwner. `depth` per superpixel: its depth in the view's camera, <= 0 without depth.
// Ids in `labelIds` at or beyond depth.size() are treated as superpixels without depth.
std::vector<uint32_t> seamFillOwners(std::span<const uint32_t> labelIds, uint32_t width,
                                     uint32_t height, std::span<const float> depth,
                                     int radius = kSeamFillRadius,
                                     double tolerance = kSeamFillDepthTolerance);

}  // namespace tessera::frame
