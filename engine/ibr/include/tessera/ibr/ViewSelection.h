#pragma once
// Runtime view selection: the k input views nearest a novel camera.

#include "tessera/ibr/Camera.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace tessera::ibr {

// What selection needs of a view: its centre and unit viewing direction (world).
struct ViewPose {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();

    static ViewPose of(const Camera& camera) { return {camera.centre(), camera.forward()}; }
};

struct ViewSelectionOptions {
    int count = 4;  // k
    // score = |C_i - C| / distanceScale + angleWeight * angle(forward_i, forward) [radians].
    // distanceScale (world units) makes the score scale-free: use the capture's typical
    // camera spacing (medianCameraSpacing); angleWeight = 1 equates one radian with it.
    double distanceScale = 1.0;
    double angleWeight = 1.0;
    double maxAngleDegrees = 90.0;  // views whose direction differs more face away: rejected
};

// Indices of up to options.count views, best (lowest score) first; ties go to the lower
// index, so the result is deterministic. Views facing away, with a non-finite pose or a
// zero forward vector are never chosen. Safe for untrusted poses.
std::vector<int> selectViews(const ViewPose& novel, std::span<const ViewPose> views,
                             const ViewSelectionOptions& options = {});

// The score used by selectViews, or +infinity for a rejected view.
double viewScore(const ViewPose& novel, const ViewPose& view, const ViewSelectionOptions& options);

// The median over views of the distance to the nearest other view's centre (world units),
// a natural distanceScale; 1 for fewer than two views or when all centres coincide.
double medianCameraSpacing(std::span<const ViewPose> views);

}  // namespace tessera::ibr
