// COLMAP's camera model names, ids and parameter counts: the names and distortion
// coefficients are ibr::Lens's (one table), the pinhole part has 3 parameters (f, cx, cy) or
// 4 (fx, fy, cx, cy).
#include "colmap/ColmapModel.h"
#include "tessera/ibr/Lens.h"

namespace tessera::colmap {
namespace {

constexpr int kModelCount = 11;

ibr::LensModel lensModel(CameraModel model) { return static_cast<ibr::LensModel>(model); }

bool hasSingleFocal(CameraModel model) {
    return model == CameraModel::SimplePinhole || model == CameraModel::SimpleRadial || model == CameraModel::Radial ||
           model == CameraModel::SimpleRadialFisheye || model == CameraModel::RadialFisheye;
}

}  // namespace

std::string_view cameraModelName(CameraModel model) {
    return ibr::lensModelName(lensModel(model));
}

int cameraModelParamCount(CameraModel model) {
    return (hasSingleFocal(model) ? 3 : 4) + ibr::lensCoefficientCount(lensModel(model));
}

Result<CameraModel> cameraModelFromName(std::string_view name) {
    if (auto model = ibr::lensModelFromName(name)) return static_cast<CameraModel>(*model);
    return makeError("unknown camera model '{}'", name);
}

Result<CameraModel> cameraModelFromId(int id) {
    if (id < 0 || id >= kModelCount) return makeError("unknown camera model id {}", id);
    return static_cast<CameraModel>(id);
}

}  // namespace tessera::colmap
