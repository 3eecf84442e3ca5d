#include "colmap/ModelStats.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "colmap/CameraModels.h"

namespace tessera::colmap {

std::optional<double> reprojectionError(const Camera& camera, const Image& image,
                                        const Eigen::Vector3d& point,
                                        const Eigen::Vector2d& observed) {
    const Eigen::Vector3d inCamera = image.rotation.normalized() * point + image.translation;
    const auto projected = projectCameraPoint(camera, inCamera);
    if (!projected) return std::nullopt;
    return (*projected - observed).norm();
}

ModelStats computeModelStats(const Model& model) {
    ModelStats stats;
    stats.cameras = model.cameras.size();
    stats.images = model.images.size();
    stats.points = model.points.size();

    std::vector<double> errors;
    double storedSum = 0;
    for (const auto& [id, point] : model.points) {
        stats.observations += point.track.size();
        storedSum += point.error;
        for (const TrackElement& element : point.track) {
            const Image& image = model.images.at(element.imageId);
            const Camera& camera = model.cameras.at(image.cameraId);
            const auto error = reprojectionError(camera, image, point.position,
                                                 image.observations[element.observationIndex].xy);
            if (error)
                errors.push_back(*error);
            else
                ++stats.behindCamera;
        }
    }
    if (!model.points.empty()) {
        stats.meanTrackLength =
            static_cast<double>(stats.observations) / static_cast<double>(model.points.size());
        stats.meanStoredError = storedSum / static_cast<double>(model.points.size());
    }
    if (!errors.empty()) {
        double sum = 0;
        for (double e : errors) sum += e;
        stats.meanReprojectionError = sum / static_cast<double>(errors.size());
        stats.maxReprojectionError = *std::max_element(errors.begin(), errors.end());
        auto middle = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
        std::nth_element(errors.begin(), middle, errors.end());
        stats.medianReprojectionError = *middle;
    }

    size_t matchedTotal = 0;
    stats.minObservationsPerImage = model.images.empty() ? 0 : std::numeric_limits<size_t>::max();
    for (const auto& [id, image] : model.images) {
        size_t matched = 0;
        for (const Observation& observation : image.observations)
            if (observation.point3DId != kInvalidPoint3D) ++matched;
        stats.unmatchedKeypoints += image.observations.size() - matched;
        matchedTotal += matched;
        stats.minObservationsPerImage = std::min(stats.minObservationsPerImage, matched);
        stats.maxObservationsPerImage = std::max(stats.maxObservationsPerImage, matched);
    }
    if (!model.images.empty())
        stats.meanObservationsPerImage =
            static_cast<double>(matchedTotal) / static_cast<double>(model.images.size());
    return stats;
}

}  // namespace tessera::colmap
