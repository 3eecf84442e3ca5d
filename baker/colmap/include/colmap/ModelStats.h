#pragma once
// Summary numbers of a COLMAP model, with the reprojection error recomputed from the poses
// and cameras (not the stored per-point errors), for capture-info and the tests.

#include <cstddef>
#include <optional>

#include "colmap/ColmapModel.h"

namespace tessera::colmap {

struct ModelStats {
    size_t cameras = 0;
    size_t images = 0;
    size_t points = 0;
    size_t observations = 0;        // track elements (2D observations of 3D points)
    size_t unmatchedKeypoints = 0;  // image 2D points without a 3D point
    double meanTrackLength = 0;
    double meanReprojectionError = 0;    // recomputed, mean over observations, pixels
    double medianReprojectionError = 0;  // recomputed, pixels
    double maxReprojectionError = 0;     // recomputed, pixels
    double meanStoredError = 0;          // mean of the points' stored ERROR
    size_t behindCamera = 0;             // observations whose point lies behind the camera
    size_t minObservationsPerImage = 0;  // matched 2D points per image
    size_t maxObservationsPerImage = 0;
    double meanObservationsPerImage = 0;
};

// The model must be valid (validateModel).
ModelStats computeModelStats(const Model& model);

// Distance in pixels between the projection of `point` in `image` and `observed`; nullopt
// when the point lies behind the camera. Image and camera must belong to the same model.
std::optional<double> reprojectionError(const Camera& camera, const Image& image,
                                        const Eigen::Vector3d& point,
                                        const Eigen::Vector2d& observed);

}  // namespace tessera::colmap
