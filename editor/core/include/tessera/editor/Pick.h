#pragma once
// Which superpixel is under the mouse. In an input view: the label map at the pixel. In a
// novel view the renderer has no id output, so the pick is geometric, on the CPU: the ray
// through the clicked pixel is intersected with each candidate view's superpixel planes
// (the PLAN plane for PLAN superpixels, the fronto-parallel plane at the FPLAN depth for the
// others: SWARP is approximated by its FPLAN plane); a hit counts when it projects back into
// the view inside that same superpixel (its label-map pixel); the nearest hit wins.

#include <cstdint>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "tessera/format/PackageTypes.h"
#include "tessera/ibr/Camera.h"

namespace tessera::editor {

// The superpixel id at integer pixel (x, y); nothing outside the map.
std::optional<uint32_t> superpixelAt(const format::LabelMap& map, int x, int y);

// A point on an image shown at `origin` with `displayed` size (screen pixels) mapped to the
// image's pixel grid (imageWidth x imageHeight); nothing outside the image.
struct PixelIndex {
    int x = 0, y = 0;
};
std::optional<PixelIndex> imagePixelFromDisplay(Eigen::Vector2d origin, Eigen::Vector2d displayed,
                                                int imageWidth, int imageHeight, Eigen::Vector2d point);

// What the novel-view pick needs of one input view.
struct PickView {
    uint32_t index = 0;
    const ibr::Camera* camera = nullptr;
    const format::LabelMap* labelMap = nullptr;
    std::span<const format::SuperpixelRecord> superpixels;
    std::span<const uint8_t> labels;
};

struct PickHit {
    uint32_t view = 0;
    uint32_t superpixel = 0;
    double distance = 0;  // along the ray, world units
};

// The nearest superpixel surface seen through `pixel` (continuous pixel coordinates) of
// `camera`, over `views`; nothing when no ray hits.
std::optional<PickHit> pickNovelPixel(const ibr::Camera& camera, const Eigen::Vector2d& pixel,
                                      std::span<const PickView> views);

}  // namespace tessera::editor
