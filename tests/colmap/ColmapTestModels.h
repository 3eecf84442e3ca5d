#pragma once
// Small models shared by the COLMAP tests: every camera model, awkward doubles, an image
// without observations, unmatched observations.
#include <cmath>

#include "colmap/ColmapModel.h"

namespace tessera::colmap::testing {

inline Model makeSmallModel() {
    Model model;
    for (int id = 0; id <= static_cast<int>(CameraModel::ThinPrismFisheye); ++id) {
        Camera camera;
        camera.id = static_cast<uint32_t>(id + 1);
        camera.model = static_cast<CameraModel>(id);
        camera.width = 640 + static_cast<uint64_t>(id);
        camera.height = 480;
        for (int p = 0; p < cameraModelParamCount(camera.model); ++p)
            camera.params.push_back(p < 4 ? 500.0 + p / 3.0 : std::pow(0.1, p) * (p % 2 ? -1 : 1));
        model.cameras[camera.id] = camera;
    }
    for (uint32_t i = 1; i <= 3; ++i) {
        Image image;
        image.id = i * 10;
        image.rotation =
            Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()));
        image.translation = Eigen::Vector3d(0.1 * i, -1.0 / 3.0, 1e-17 * i);
        image.cameraId = i;
        image.name = "dir/img_" + std::to_string(i) + ".png";
        model.images[image.id] = image;
    }
    // Image 30 keeps no observations (its observation line is empty).
    for (uint64_t p = 1; p <= 4; ++p) {
        Point3D point;
        point.id = p * 7;
        point.position = Eigen::Vector3d(p / 7.0, -2.5 * p, 1e300 / p);
        point.colour = {static_cast<uint8_t>(p), 255, 0};
        point.error = 0.1 * p;
        for (uint32_t imageId : {10u, 20u}) {
            Image& image = model.images[imageId];
            point.track.push_back({imageId, static_cast<uint32_t>(image.observations.size())});
            image.observations.push_back({Eigen::Vector2d(p + 0.5, p * 1.25), point.id});
            image.observations.push_back({Eigen::Vector2d(-0.0, 3e-5), kInvalidPoint3D});
        }
        model.points[point.id] = point;
    }
    return model;
}

inline bool sameModel(const Model& a, const Model& b) {
    if (a.cameras.size() != b.cameras.size() || a.images.size() != b.images.size() ||
        a.points.size() != b.points.size())
        return false;
    for (const auto& [id, ca] : a.cameras) {
        auto it = b.cameras.find(id);
        if (it == b.cameras.end()) return false;
        const Camera& cb = it->second;
        if (ca.id != cb.id || ca.model != cb.model || ca.width != cb.width ||
            ca.height != cb.height || ca.params != cb.params)
            return false;
    }
    for (const auto& [id, ia] : a.images) {
        auto it = b.images.find(id);
        if (it == b.images.end()) return false;
        const Image& ib = it->second;
        if (ia.id != ib.id || ia.rotation.coeffs() != ib.rotation.coeffs() ||
            ia.translation != ib.translation || ia.cameraId != ib.cameraId || ia.name != ib.name ||
            ia.observations.size() != ib.observations.size())
            return false;
        for (size_t i = 0; i < ia.observations.size(); ++i)
            if (ia.observations[i].xy != ib.observations[i].xy ||
                ia.observations[i].point3DId != ib.observations[i].point3DId)
                return false;
    }
    for (const auto& [id, pa] : a.points) {
        auto it = b.points.find(id);
        if (it == b.points.end()) return false;
        const Point3D& pb = it->second;
        if (pa.id != pb.id || pa.position != pb.position || pa.colour != pb.colour ||
            pa.error != pb.error || pa.track.size() != pb.track.size())
            return false;
        for (size_t i = 0; i < pa.track.size(); ++i)
            if (pa.track[i].imageId != pb.track[i].imageId ||
                pa.track[i].observationIndex != pb.track[i].observationIndex)
                return false;
    }
    return true;
}

}  // namespace tessera::colmap::testing
