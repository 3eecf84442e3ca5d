// Model-level operations: folder resolution, format dispatch and cross-reference checks.
#include <system_error>

#include "colmap/ColmapModel.h"
#include "colmap/ModelScan.h"

namespace tessera::colmap {
namespace fs = std::filesystem;
namespace {

bool hasAll(const fs::path& dir, std::string_view extension) {
    std::error_code ec;
    for (const char* stem : {"cameras", "images", "points3D"})
        if (!fs::is_regular_file(dir / (std::string(stem) + std::string(extension)), ec))
            return false;
    return true;
}

}  // namespace

Result<ModelFormat> detectModel(const fs::path& dir, fs::path& resolved) {
    for (const fs::path& candidate : {dir, dir / "0"}) {
        resolved = candidate;
        if (hasAll(candidate, ".txt")) return ModelFormat::Text;
        if (hasAll(candidate, ".bin")) return ModelFormat::Binary;
    }
    resolved = dir;
    // Name a missing file when the folder holds part of a model (the likelier mistake).
    std::error_code ec;
    for (const fs::path& candidate : {dir, dir / "0"}) {
        for (std::string_view extension : {".txt", ".bin"}) {
            if (!fs::is_regular_file(candidate / (std::string("cameras") + std::string(extension)),
                                     ec))
                continue;
            for (const char* stem : {"images", "points3D"}) {
                const fs::path file = candidate / (std::string(stem) + std::string(extension));
                if (!fs::is_regular_file(file, ec))
                    return makeError("{}: missing (the model in {} is incomplete)", file.string(),
                                     candidate.string());
            }
        }
    }
    return makeError(
        "{}: no COLMAP model (cameras, images, points3D as .txt or .bin) in it "
        "or in its 0/ subfolder",
        dir.string());
}

Result<Model> readModel(const fs::path& dir) {
    fs::path resolved;
    TESSERA_TRY(ModelFormat format, detectModel(dir, resolved));
    return format == ModelFormat::Text ? readTextModel(resolved) : readBinaryModel(resolved);
}

Status scanModelFile(const fs::path& dir, ModelFile file, const ModelSinks& sinks) {
    fs::path resolved;
    TESSERA_TRY(ModelFormat format, detectModel(dir, resolved));
    return format == ModelFormat::Text ? scanTextModelFile(resolved, file, sinks)
                                       : scanBinaryModelFile(resolved, file, sinks);
}

ModelSinks modelSinks(Model& model) {
    ModelSinks sinks;
    sinks.camera = [&model](Camera&& camera) -> Status {
        const uint32_t id = camera.id;
        if (!model.cameras.emplace(id, std::move(camera)).second) return makeError("duplicate CAMERA_ID {}", id);
        return {};
    };
    sinks.image = [&model](Image&& image) -> Status {
        const uint32_t id = image.id;
        if (!model.images.emplace(id, std::move(image)).second) return makeError("duplicate IMAGE_ID {}", id);
        return {};
    };
    sinks.point = [&model](Point3D&& point) -> Status {
        const uint64_t id = point.id;
        if (!model.points.emplace(id, std::move(point)).second) return makeError("duplicate POINT3D_ID {}", id);
        return {};
    };
    return sinks;
}

Status writeModel(const Model& model, const fs::path& dir, ModelFormat format) {
    return format == ModelFormat::Text ? writeTextModel(model, dir) : writeBinaryModel(model, dir);
}

Status validateModel(const Model& model, std::string_view context) {
    return validateModel(model, context, context, context);
}

Status validateModel(const Model& model, std::string_view camerasContext,
                     std::string_view imagesContext, std::string_view pointsContext) {
    std::string_view context = camerasContext;
    for (const auto& [id, camera] : model.cameras) {
        const size_t expected = static_cast<size_t>(cameraModelParamCount(camera.model));
        if (camera.params.size() != expected)
            return makeError("{}: camera {} ({}) has {} parameters, the model takes {}", context,
                             id, cameraModelName(camera.model), camera.params.size(), expected);
    }
    context = imagesContext;
    for (const auto& [id, image] : model.images) {
        if (!model.cameras.contains(image.cameraId))
            return makeError("{}: image {} ({}) refers to unknown camera {}", context, id,
                             image.name, image.cameraId);
        for (size_t i = 0; i < image.observations.size(); ++i) {
            const uint64_t pointId = image.observations[i].point3DId;
            if (pointId != kInvalidPoint3D && !model.points.contains(pointId))
                return makeError("{}: image {} ({}) observation {} refers to unknown point {}",
                                 context, id, image.name, i, pointId);
        }
    }
    context = pointsContext;
    for (const auto& [id, point] : model.points) {
        for (const TrackElement& element : point.track) {
            auto image = model.images.find(element.imageId);
            if (image == model.images.end())
                return makeError("{}: point {} track refers to unknown image {}", context, id,
                                 element.imageId);
            const auto& observations = image->second.observations;
            if (element.observationIndex >= observations.size())
                return makeError(
                    "{}: point {} track refers to observation {} of image {}, "
                    "which has {} observations",
                    context, id, element.observationIndex, element.imageId, observations.size());
            if (observations[element.observationIndex].point3DId != id)
                return makeError(
                    "{}: point {} track refers to observation {} of image {}, "
                    "which does not observe it",
                    context, id, element.observationIndex, element.imageId);
        }
    }
    return {};
}

}  // namespace tessera::colmap
