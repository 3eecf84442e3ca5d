#include "ColmapTextFormat.h"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace tessera::colmap::text {
namespace {

double meanOf(size_t total, size_t count) {
    return count == 0 ? 0.0 : static_cast<double>(total) / static_cast<double>(count);
}

}  // namespace

// COLMAP's text reader splits on spaces, so a name with white space cannot round-trip.
Status checkNames(const Model& model, const std::filesystem::path& dir) {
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

void appendImagesHeader(std::string& out, size_t images, size_t observations) {
    fmt::format_to(std::back_inserter(out),
                   "# Image list with two lines of data per image:\n"
                   "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
                   "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
                   "# Number of images: {}, mean observations per image: {:.6f}\n",
                   images, meanOf(observations, images));
}

void appendImagePose(std::string& out, uint32_t id, const Image& image) {
    const Eigen::Quaterniond& q = image.rotation;
    const Eigen::Vector3d& t = image.translation;
    fmt::format_to(std::back_inserter(out), "{} {} {} {} {} {} {} {} {} {}\n", id, q.w(), q.x(),
                   q.y(), q.z(), t.x(), t.y(), t.z(), image.cameraId, image.name);
}

void appendObservation(std::string& out, bool first, const Eigen::Vector2d& xy,
                       uint64_t point3DId) {
    if (!first) out += ' ';
    if (point3DId == kInvalidPoint3D)
        fmt::format_to(std::back_inserter(out), "{} {} -1", xy.x(), xy.y());
    else
        fmt::format_to(std::back_inserter(out), "{} {} {}", xy.x(), xy.y(), point3DId);
}

void appendPointsHeader(std::string& out, size_t points, size_t trackElements) {
    fmt::format_to(std::back_inserter(out),
                   "# 3D point list with one line of data per point:\n"
                   "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, "
                   "POINT2D_IDX)\n"
                   "# Number of points: {}, mean track length: {:.6f}\n",
                   points, meanOf(trackElements, points));
}

void appendPoint(std::string& out, uint64_t id, const Eigen::Vector3d& p,
                 const std::array<uint8_t, 3>& colour, double error) {
    fmt::format_to(std::back_inserter(out), "{} {} {} {} {} {} {} {}", id, p.x(), p.y(), p.z(),
                   colour[0], colour[1], colour[2], error);
}

void appendTrackElement(std::string& out, uint32_t imageId, uint32_t observationIndex) {
    fmt::format_to(std::back_inserter(out), " {} {}", imageId, observationIndex);
}

}  // namespace tessera::colmap::text
