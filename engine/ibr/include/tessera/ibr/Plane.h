#pragma once
// Planes for the PLAN method: least-squares and RANSAC fits of a superpixel's 3D points, and
// the grazing-angle test that rejects planes whose quad would explode.

#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace tessera::ibr {

// The plane {X : normal . X + d = 0}, normal of unit length, in world coordinates.
struct Plane {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double d = 0;

    // Signed distance of a point (world units); positive on the side the normal points to.
    double signedDistance(const Eigen::Vector3d& x) const { return normal.dot(x) + d; }
    // The same plane with its normal flipped, if needed, so that `point` lies on the
    // positive side (used to give fitted planes a deterministic orientation).
    Plane orientedTowards(const Eigen::Vector3d& point) const;
};

// Least-squares plane (SVD of the centred points): minimises the sum of squared orthogonal
// distances. Returns nothing for fewer than 3 points, non-finite points or (near-)collinear
// points. Safe for untrusted input.
std::optional<Plane> fitPlaneLeastSquares(std::span<const Eigen::Vector3d> points);

struct PlaneRansacOptions {
    // A point is an inlier when |signed distance| <= inlierThreshold * (its depth in the
    // view) when relativeThreshold, else <= inlierThreshold world units. Relative is
    // scale-free: SfM noise grows with depth.
    double inlierThreshold = 0.01;
    bool relativeThreshold = true;
    int minPoints = 5;            // fewer points (after filtering): no plane
    int minInliers = 4;           // fewer inliers: no plane
    double minInlierRatio = 0.5;  // inliers / all input points
    int iterations = 200;
    std::uint32_t seed = 1;  // std::mt19937 seed: same input -> same plane
    // Preliminary outlier filter: points whose depth differs from the median depth by more
    // than madFactor * 1.4826 * MAD are dropped before RANSAC. 0 disables the filter.
    double madFactor = 3.5;
};

struct PlaneFit {
    Plane plane;               // refitted on the inliers, normal facing the view's centre
    std::vector<int> inliers;  // indices into the input points, ascending
    double inlierRatio = 0;    // inliers / input points
    double rmsResidual = 0;    // RMS distance of the inliers to the plane (world units)
};

// RANSAC plane through `points` (world) as seen from `view` (depths are taken in it),
// followed by a least-squares refit on the inliers. Deterministic for a given seed.
// Returns an error saying why when no acceptable plane exists (too few points, too few
// inliers, degenerate configuration). Safe for untrusted input (non-finite points are
// treated as outliers).
Result<PlaneFit> fitPlaneRansac(const Camera& view, std::span<const Eigen::Vector3d> points,
                                const PlaneRansacOptions& options = {});

// Angle in degrees (0..90) between the plane's normal line and the viewing ray of `view`
// through `pixel`; 90 means the ray grazes the plane.
double viewingAngleDegrees(const Plane& plane, const Camera& view, const Eigen::Vector2d& pixel);

// True when the plane is seen at a grazing angle from `view` at `pixel` (the superpixel's
// centre): viewingAngleDegrees > maxAngleDegrees (e.g. 80).
bool isGrazing(const Plane& plane, const Camera& view, const Eigen::Vector2d& pixel,
               double maxAngleDegrees = 80.0);

}  // namespace tessera::ibr
