#pragma once
// A view's observations of 3D points, as the import hands them to the stages of the bake
// and to densify.

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

namespace tessera::baker {

// One observation of a 3D point in this view, as recorded by structure from motion.
struct PointObservation {
    std::uint64_t pointId = 0;
    Eigen::Vector3d world{0, 0, 0};
    Eigen::Vector2d pixel{0, 0};  // observed position (pixel-centre convention of ibr::Camera)
    // Views that see the point: for a dense point, the views whose depth maps agreed on it
    // (its .vis entry); 0 where unknown (an SfM track, verified by structure from motion).
    std::uint32_t views = 0;
};

// Sorted, unique point ids of a view's observations.
std::vector<std::uint64_t> sortedPointIds(std::span<const PointObservation> observations);

}  // namespace tessera::baker
