#pragma once
// A package's camera record (COLMAP convention: world-to-camera rotation and translation,
// pinhole intrinsics) as an ibr::Camera.

#include "tessera/format/PackageTypes.h"
#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

Camera cameraFromRecord(const format::CameraRecord& record);

}  // namespace tessera::ibr
