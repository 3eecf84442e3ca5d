// COLMAP text model writer. The lines are ColmapTextFormat.h's (shortest round-trip
// doubles, so a model read back is bit-identical); the output is deterministic (maps
// iterate in id order).
#include "ColmapTextFormat.h"
#include "colmap/ColmapModel.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

std::string imagesText(const Model& model) {
    size_t observations = 0;
    for (const auto& [id, image] : model.images) observations += image.observations.size();
    std::string out;
    text::appendImagesHeader(out, model.images.size(), observations);
    for (const auto& [id, image] : model.images) {
        text::appendImagePose(out, id, image);
        bool first = true;
        for (const Observation& observation : image.observations) {
            text::appendObservation(out, first, observation.xy, observation.point3DId);
            first = false;
        }
        out += '\n';
    }
    return out;
}

std::string pointsText(const Model& model) {
    size_t elements = 0;
    for (const auto& [id, point] : model.points) elements += point.track.size();
    std::string out;
    text::appendPointsHeader(out, model.points.size(), elements);
    for (const auto& [id, point] : model.points) {
        text::appendPoint(out, id, point.position, point.colour, point.error);
        for (const TrackElement& element : point.track)
            text::appendTrackElement(out, element.imageId, element.observationIndex);
        out += '\n';
    }
    return out;
}

}  // namespace

Status writeTextModel(const Model& model, const fs::path& dir) {
    TESSERA_CHECK(validateModel(model, dir.string()));
    TESSERA_CHECK(text::checkNames(model, dir));
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError("{}: cannot create folder: {}", dir.string(), ec.message());
    TESSERA_CHECK(writeTextFileAtomic(dir / "cameras.txt", text::camerasText(model)));
    TESSERA_CHECK(writeTextFileAtomic(dir / "images.txt", imagesText(model)));
    TESSERA_CHECK(writeTextFileAtomic(dir / "points3D.txt", pointsText(model)));
    return {};
}

}  // namespace tessera::colmap
