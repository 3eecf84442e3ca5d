#pragma once
// A COLMAP sparse model (cameras, images, points3D) in memory, and its text and binary
// readers and writers. The layouts follow COLMAP's documentation (Output Format). Readers
// are safe for untrusted input: malformed files give an Error naming the file, the line (text)
// or byte offset (binary) and what is wrong.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/ibr/Lens.h"

namespace tessera::colmap {

// COLMAP's camera model ids (src/colmap/sensor/models.h), in id order: the engine's lens
// models, which number them as COLMAP does.
using CameraModel = ibr::LensModel;

// "PINHOLE" etc. as COLMAP spells them; number of parameters each model takes.
std::string_view cameraModelName(CameraModel model);
Result<CameraModel> cameraModelFromName(std::string_view name);
Result<CameraModel> cameraModelFromId(int id);
int cameraModelParamCount(CameraModel model);

constexpr uint64_t kInvalidPoint3D = static_cast<uint64_t>(-1);

struct Camera {
    uint32_t id = 0;
    CameraModel model = CameraModel::Pinhole;
    uint64_t width = 0;
    uint64_t height = 0;
    std::vector<double> params;  // in COLMAP's order for the model (f/fx, fy, cx, cy, ...)
};

struct Observation {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // pixel position, COLMAP convention
    uint64_t point3DId = kInvalidPoint3D;          // kInvalidPoint3D when unmatched
};

struct Image {
    uint32_t id = 0;
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world -> camera
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();         // world -> camera
    uint32_t cameraId = 0;
    std::string name;  // path relative to the images folder
    std::vector<Observation> observations;
};

struct TrackElement {
    uint32_t imageId = 0;
    uint32_t observationIndex = 0;  // index into Image::observations
};

struct Point3D {
    uint64_t id = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::array<uint8_t, 3> colour{0, 0, 0};
    double error = 0;  // mean reprojection error in pixels
    std::vector<TrackElement> track;
};

struct Model {
    std::map<uint32_t, Camera> cameras;
    std::map<uint32_t, Image> images;
    std::map<uint64_t, Point3D> points;
};

enum class ModelFormat { Text, Binary };

// Reads a model folder: `dir/cameras.txt|bin`, ... or, if those are absent, `dir/0/...`.
// Text is used when both forms are present. Cross-references are validated (camera ids,
// track image ids and observation indices, observation point ids).
Result<Model> readModel(const std::filesystem::path& dir);
Result<Model> readTextModel(const std::filesystem::path& dir);
Result<Model> readBinaryModel(const std::filesystem::path& dir);
// The text reader on file contents already in memory; `dir` only names the files in errors.
Result<Model> parseTextModel(std::string_view cameras, std::string_view images,
                             std::string_view points, const std::filesystem::path& dir);
// The binary reader on file contents already in memory; `dir` only names the files in errors.
Result<Model> parseBinaryModel(std::span<const std::byte> cameras,
                               std::span<const std::byte> images, std::span<const std::byte> points,
                               const std::filesystem::path& dir);

// Writes the three files atomically into dir (created if missing). Deterministic: the same
// model gives the same bytes. Text doubles use the shortest form that reads back exactly.
Status writeModel(const Model& model, const std::filesystem::path& dir, ModelFormat format);
Status writeTextModel(const Model& model, const std::filesystem::path& dir);
Status writeBinaryModel(const Model& model, const std::filesystem::path& dir);

// Checks the cross-references readModel checks (every image's camera exists, every track
// element names an existing image and an observation index inside it that observes this
// point, every matched observation names an existing point), and that each camera has the
// parameter count of its model. `context` prefixes the errors (e.g. the model folder).
Status validateModel(const Model& model, std::string_view context);
// The same, with errors about cameras, images and tracks prefixed by their own context (the
// readers pass the file each comes from).
Status validateModel(const Model& model, std::string_view camerasContext,
                     std::string_view imagesContext, std::string_view pointsContext);

// Which form readModel would read in dir (after resolving dir/0), or an error when neither
// a complete text nor a complete binary model is there. Sets `resolved` to the folder used.
Result<ModelFormat> detectModel(const std::filesystem::path& dir, std::filesystem::path& resolved);

}  // namespace tessera::colmap
