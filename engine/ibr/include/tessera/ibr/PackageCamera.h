#pragma once
// A package's camera record (COLMAP convention: world-to-camera rotation and translation,
// pinhole intrinsics) as an ibr::Camera.

#include "tessera/core/Result.h"
#include "tessera/format/PackageTypes.h"
#include "tessera/ibr/Camera.h"

namespace tessera::ibr {

Camera cameraFromRecord(const format::CameraRecord& record);
// The record as the runtime will use it, by the rules of CameraCheck.h (shared with the
// baker's import): an error says what is wrong; the caller names the package and view.
Status checkCameraRecord(const format::CameraRecord& record);

}  // namespace tessera::ibr
