#pragma once
// The lens a synthetic capture is photographed through: none (a pinhole, by default), or one
// of COLMAP's distortion models, so that the import's undistortion and the evaluation's
// resampling through the lens are tested against a capture whose truth is known.

#include <string_view>

#include "colmap/ColmapModel.h"
#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Lens.h"

namespace tessera::synth {

// "pinhole"; "simple-radial" or "opencv", with typical coefficients of a phone's lens (a
// mild pincushion, and a barrel with tangential terms); or COLMAP's name of a model and its
// coefficients, "SIMPLE_RADIAL:0.03", "OPENCV:-0.05,0.01,0.001,0".
Result<ibr::Lens> parseSynthLens(std::string_view text);

// The COLMAP camera of intrinsics `k` through `lens` (PINHOLE for none).
colmap::Camera lensCamera(uint32_t id, const ibr::Intrinsics& k, const ibr::Lens& lens);

}  // namespace tessera::synth
