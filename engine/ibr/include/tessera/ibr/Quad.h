#pragma once
// The planar methods' geometry: a superpixel's bounding box back-projected onto a plane
// (PLAN) or onto the fronto-parallel plane at its median depth (FPLAN), and the homography
// such a plane induces between two views.

#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Plane.h"

#include <Eigen/Core>

#include <array>

namespace tessera::ibr {

// An axis-aligned box in continuous pixel coordinates (COLMAP convention: pixel (i, j)
// covers [i, i+1] x [j, j+1], its centre is (i + 0.5, j + 0.5)).
struct PixelBox {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    // The box covering the pixels minX..maxX, minY..maxY (inclusive pixel indices).
    static PixelBox fromPixels(int minX, int minY, int maxX, int maxY) {
        return PixelBox{double(minX), double(minY), double(maxX) + 1, double(maxY) + 1};
    }
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    Eigen::Vector2d centre() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
    // Corners in the order (x0,y0), (x1,y0), (x1,y1), (x0,y1).
    std::array<Eigen::Vector2d, 4> corners() const {
        return {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x1, y1),
                Eigen::Vector2d(x0, y1)};
    }
};

// A superpixel's 3D quad: the world points of the box corners, in PixelBox::corners() order.
struct Quad {
    std::array<Eigen::Vector3d, 4> corners;
};

// The world point where the ray of `view` through `pixel` meets `plane`. Fails when the ray
// is (near-)parallel to the plane (|cos| of the angle between ray and normal below
// minCosine) or the hit is behind the camera. Safe for untrusted input.
Result<Eigen::Vector3d> intersectPixelRay(const Camera& view, const Eigen::Vector2d& pixel,
                                          const Plane& plane, double minCosine = 1e-3);

// The plane parallel to the image plane of `view` at camera depth `depth` (> 0).
Plane frontoParallelPlane(const Camera& view, double depth);

// PLAN: the box back-projected from `view` onto `plane`. Fails cleanly (message says which
// corner) when a corner ray is (near-)parallel to the plane or hits it behind the camera.
Result<Quad> backProjectBox(const Camera& view, const PixelBox& box, const Plane& plane,
                            double minCosine = 1e-3);

// FPLAN: the box back-projected onto the fronto-parallel plane at camera depth `depth`.
// Fails for a non-finite or non-positive depth.
Result<Quad> backProjectBoxFronto(const Camera& view, const PixelBox& box, double depth);

// The homography induced by `plane` that maps pixels of `from` (homogeneous, (u, v, 1)) to
// pixels of `to`: H = K_to (R - t n^T / d) K_from^-1 with (R, t) the relative pose and
// (n, d) the plane in `from`'s camera frame. Fails when the plane passes (nearly) through
// the centre of `from` (degenerate). Normalised so that H(2,2) = 1 when it is not ~0.
Result<Eigen::Matrix3d> planeHomography(const Camera& from, const Camera& to, const Plane& plane);

// Applies a homography to a pixel; nothing when the point maps to infinity.
std::optional<Eigen::Vector2d> applyHomography(const Eigen::Matrix3d& h, const Eigen::Vector2d& p);

}  // namespace tessera::ibr
