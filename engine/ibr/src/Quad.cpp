#include "tessera/ibr/Quad.h"

#include <cmath>

namespace tessera::ibr {

Result<Eigen::Vector3d> intersectPixelRay(const Camera& view, const Eigen::Vector2d& pixel,
                                          const Plane& plane, double minCosine) {
    if (!pixel.allFinite() || !plane.normal.allFinite() || !std::isfinite(plane.d))
        return makeError("ray-plane intersection: non-finite input");
    const Eigen::Vector3d origin = view.centre();
    const Eigen::Vector3d dir = view.rayDirection(pixel);
    const double cosine = plane.normal.dot(dir);
    if (!(std::abs(cosine) >= minCosine))
        return makeError("ray through ({:.1f}, {:.1f}) is parallel to the plane", pixel.x(),
                         pixel.y());
    const double s = -plane.signedDistance(origin) / cosine;
    if (!(s > 0))
        return makeError("ray through ({:.1f}, {:.1f}) meets the plane behind the camera",
                         pixel.x(), pixel.y());
    return Eigen::Vector3d(origin + s * dir);
}

Plane frontoParallelPlane(const Camera& view, double depth) {
    // Points at camera depth z: forward . (X - C) = z.
    const Eigen::Vector3d n = view.forward();
    return Plane{n, -n.dot(view.centre()) - depth};
}

Result<Quad> backProjectBox(const Camera& view, const PixelBox& box, const Plane& plane,
                            double minCosine) {
    Quad quad;
    const auto corners = box.corners();
    for (std::size_t i = 0; i < 4; ++i) {
        auto hit = intersectPixelRay(view, corners[i], plane, minCosine);
        if (!hit) return hit.error().withContext(fmt::format("quad corner {}", i));
        quad.corners[i] = *hit;
    }
    return quad;
}

Result<Quad> backProjectBoxFronto(const Camera& view, const PixelBox& box, double depth) {
    if (!(depth > 0) || !std::isfinite(depth))
        return makeError("fronto-parallel quad: invalid depth {}", depth);
    Quad quad;
    const auto corners = box.corners();
    for (std::size_t i = 0; i < 4; ++i) quad.corners[i] = view.unproject(corners[i], depth);
    return quad;
}

Result<Eigen::Matrix3d> planeHomography(const Camera& from, const Camera& to, const Plane& plane) {
    // Plane in `from`'s frame: n_f . Xc + d_f = 0 with n_f = R_f n, d_f = d - n_f . t_f.
    const Eigen::Vector3d nf = from.rotation() * plane.normal;
    const double df = plane.d - nf.dot(from.translation());
    const double scale = std::max(1.0, from.translation().norm());
    if (!(std::abs(df) > 1e-12 * scale) || !std::isfinite(df))
        return makeError("plane homography: the plane passes through the source camera");
    const Eigen::Matrix3d rel = to.rotation() * from.rotation().transpose();
    const Eigen::Vector3d t = to.translation() - rel * from.translation();
    // On the plane 1 = -n_f . Xc / d_f, so Xc_to = rel Xc + t = (rel - t n_f^T / d_f) Xc.
    Eigen::Matrix3d h = to.K() * (rel - t * nf.transpose() / df) * from.Kinv();
    if (std::abs(h(2, 2)) > 1e-12) h /= h(2, 2);
    return h;
}

std::optional<Eigen::Vector2d> applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
    const Eigen::Vector3d q = h * p.homogeneous();
    if (!(std::abs(q.z()) > 1e-12)) return std::nullopt;
    return Eigen::Vector2d(q.x() / q.z(), q.y() / q.z());
}

}  // namespace tessera::ibr
