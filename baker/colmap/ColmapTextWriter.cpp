// COLMAP text model writer. Doubles are written with fmt's shortest round-trip form, so a
// model read back is bit-identical, and the output is deterministic (maps iterate in id
// order). The comment headers follow COLMAP's own writer.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "colmap/ColmapModel.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

std::string camerasText(const Model& model) {
    std::string out;
    auto it = std::back_inserter(out);
    fmt::format_to(it,
                   "# Camera list with one line of data per camera:\n"
                   "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
                   "# Number of cameras: {}\n",
                   model.cameras.size());
    for (const auto& [id, camera] : model.cameras) {
        fmt::format_to(it, "{} {} {} {}", id, cameraModelName(camera.model), camera.width,
                       camera.height);
        for (double param : camera.params) fmt::format_to(it, " {}", param);
        out += '\n';
    }
    return out;
}

std::string imagesText(const Model& model) {
    size_t observations = 0;
    for (const auto& [id, image] : model.images) observations += image.observations.size();
    const double mean = model.images.empty() ? 0.0
                                             : static_cast<double>(observations) /
                                                   static_cast<double>(model.images.size());
    std::string out;
    auto it = std::back_inserter(out);
    fmt::format_to(it,
                   "# Image list with two lines of data per image:\n"
                   "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
                   "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
                   "# Number of images: {}, mean observations per image: {:.6f}\n",
                   model.images.size(), mean);
    for (const auto& [id, image] : model.images) {
        const Eigen::Quaterniond& q = image.rotation;
        const Eigen::Vector3d& t = image.translation;
        fmt::format_to(it, "{} {} {} {} {} {} {} {} {} {}\n", id, q.w(), q.x(), q.y(), q.z(), t.x(),
                       t.y(), t.z(), image.cameraId, image.name);
        bool first = true;
        for (const Observation& observation : image.observations) {
            if (!first) out += ' ';
            first = false;
            if (observation.point3DId == kInvalidPoint3D)
                fmt::format_to(it, "{} {} -1", observation.xy.x(), observation.xy.y());
            else
                fmt::format_to(it, "{} {} {}", observation.xy.x(), observation.xy.y(),
                               observation.point3DId);
        }
        out += '\n';
    }
    return out;
}

std::string pointsText(const Model& model) {
    size_t elements = 0;
    for (const auto& [id, point] : model.points) elements += point.track.size();
    const double mean = model.points.empty() ? 0.0
                                             : static_cast<double>(elements) /
                                                   static_cast<double>(model.points.size());
    std::string out;
    auto it = std::back_inserter(out);
    fmt::format_to(it,
                   "# 3D point list with one line of data per point:\n"
                   "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, "
                   "POINT2D_IDX)\n"
                   "# Number of points: {}, mean track length: {:.6f}\n",
                   model.points.size(), mean);
    for (const auto& [id, point] : model.points) {
        const Eigen::Vector3d& p = point.position;
        fmt::format_to(it, "{} {} {} {} {} {} {} {}", id, p.x(), p.y(), p.z(), point.colour[0],
                       point.colour[1], point.colour[2], point.error);
        for (const TrackElement& element : point.track)
            fmt::format_to(it, " {} {}", element.imageId, element.observationIndex);
        out += '\n';
    }
    return out;
}

// COLMAP's text reader splits on spaces, so a name with white space cannot round-trip.
Status checkNames(const Model& model, const fs::path& dir) {
    for (const auto& [id, image] : model.images) {
        const bool bad =
            image.name.empty() || std::any_of(image.name.begin(), image.name.end(), [](char c) {
                return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0';
            });
        if (bad)
            return makeError(
                "{}: image {} name '{}' is empty or contains white space, which "
                "COLMAP's text format cannot hold",
                (dir / "images.txt").string(), id, image.name);
    }
    return {};
}

}  // namespace

Status writeTextModel(const Model& model, const fs::path& dir) {
    TESSERA_CHECK(validateModel(model, dir.string()));
    TESSERA_CHECK(checkNames(model, dir));
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot create folder: {}", dir.string(), ec.message());
    TESSERA_CHECK(writeTextFileAtomic(dir / "cameras.txt", camerasText(model)));
    TESSERA_CHECK(writeTextFileAtomic(dir / "images.txt", imagesText(model)));
    TESSERA_CHECK(writeTextFileAtomic(dir / "points3D.txt", pointsText(model)));
    return {};
}

}  // namespace tessera::colmap
