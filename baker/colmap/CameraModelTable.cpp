// COLMAP's camera model names, ids and parameter counts (src/colmap/sensor/models.h).
#include <array>

#include "colmap/ColmapModel.h"

namespace tessera::colmap {
namespace {

struct ModelInfo {
    CameraModel model;
    std::string_view name;
    int paramCount;
};

constexpr std::array<ModelInfo, 11> kModels{{
    {CameraModel::SimplePinhole, "SIMPLE_PINHOLE", 3},
    {CameraModel::Pinhole, "PINHOLE", 4},
    {CameraModel::SimpleRadial, "SIMPLE_RADIAL", 4},
    {CameraModel::Radial, "RADIAL", 5},
    {CameraModel::OpenCV, "OPENCV", 8},
    {CameraModel::OpenCVFisheye, "OPENCV_FISHEYE", 8},
    {CameraModel::FullOpenCV, "FULL_OPENCV", 12},
    {CameraModel::FOV, "FOV", 5},
    {CameraModel::SimpleRadialFisheye, "SIMPLE_RADIAL_FISHEYE", 4},
    {CameraModel::RadialFisheye, "RADIAL_FISHEYE", 5},
    {CameraModel::ThinPrismFisheye, "THIN_PRISM_FISHEYE", 12},
}};

const ModelInfo& info(CameraModel model) {
    const auto index = static_cast<size_t>(model);
    assert(index < kModels.size());
    return kModels[index];
}

}  // namespace

std::string_view cameraModelName(CameraModel model) {
    return info(model).name;
}

int cameraModelParamCount(CameraModel model) {
    return info(model).paramCount;
}

Result<CameraModel> cameraModelFromName(std::string_view name) {
    for (const ModelInfo& entry : kModels)
        if (entry.name == name) return entry.model;
    return makeError("unknown camera model '{}'", name);
}

Result<CameraModel> cameraModelFromId(int id) {
    if (id < 0 || static_cast<size_t>(id) >= kModels.size())
        return makeError("unknown camera model id {}", id);
    return kModels[static_cast<size_t>(id)].model;
}

}  // namespace tessera::colmap
