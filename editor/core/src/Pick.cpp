#include "tessera/editor/Pick.h"

#include <cmath>

#include "tessera/ibr/Quad.h"

namespace tessera::editor {

std::optional<uint32_t> superpixelAt(const format::LabelMap& map, int x, int y) {
    if (x < 0 || y < 0 || x >= int(map.width) || y >= int(map.height)) return std::nullopt;
    const size_t i = size_t(y) * map.width + size_t(x);
    if (i >= map.ids.size()) return std::nullopt;
    return map.ids[i];
}

std::optional<PixelIndex> imagePixelFromDisplay(Eigen::Vector2d origin, Eigen::Vector2d displayed,
                                                int imageWidth, int imageHeight, Eigen::Vector2d point) {
    if (displayed.x() <= 0 || displayed.y() <= 0 || imageWidth <= 0 || imageHeight <= 0) return std::nullopt;
    const Eigen::Vector2d t = (point - origin).cwiseQuotient(displayed);
    if (!(t.x() >= 0 && t.y() >= 0 && t.x() < 1 && t.y() < 1)) return std::nullopt;
    const int x = std::min(imageWidth - 1, static_cast<int>(std::floor(t.x() * imageWidth)));
    const int y = std::min(imageHeight - 1, static_cast<int>(std::floor(t.y() * imageHeight)));
    return PixelIndex{x, y};
}

std::optional<PickHit> pickNovelPixel(const ibr::Camera& camera, const Eigen::Vector2d& pixel,
                                      std::span<const PickView> views) {
    std::optional<PickHit> best;
    const Eigen::Vector3d origin = camera.centre();
    for (const PickView& v : views) {
        if (!v.camera || !v.labelMap) continue;
        for (size_t s = 0; s < v.superpixels.size(); ++s) {
            const format::SuperpixelRecord& r = v.superpixels[s];
            const bool plan = s < v.labels.size() && v.labels[s] == uint8_t(format::RenderLabel::Plan) &&
                              (r.flags & format::kSuperpixelHasPlane);
            ibr::Plane plane;
            if (plan) {
                plane.normal = Eigen::Vector3d(r.planPlane[0], r.planPlane[1], r.planPlane[2]);
                plane.d = r.planPlane[3];
            } else {
                if (!(r.fplanDepth > 0) || !std::isfinite(r.fplanDepth)) continue;
                plane = ibr::frontoParallelPlane(*v.camera, r.fplanDepth);
            }
            const auto hit = ibr::intersectPixelRay(camera, pixel, plane);
            if (!hit) continue;
            const double distance = (*hit - origin).norm();
            if (best && distance >= best->distance) continue;
            const auto p = v.camera->project(*hit);
            if (!p || !v.camera->inImage(*p)) continue;
            const auto id = superpixelAt(*v.labelMap, int(std::floor(p->x())), int(std::floor(p->y())));
            if (id && *id == s) best = PickHit{v.index, static_cast<uint32_t>(s), distance};
        }
    }
    return best;
}

}  // namespace tessera::editor
