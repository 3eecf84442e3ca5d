#pragma once
// Camera paths of the synthetic capture: input views on a sideways walk with hand-held
// jitter, and test views both on the path (between input views: interpolation) and off it
// (forward/back of the path and turned: free viewpoint). All deterministic from the seed.

#include <cstdint>
#include <string>
#include <vector>

#include "synth/SceneRecipe.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Lens.h"

namespace tessera::synth {

struct SynthView {
    std::string name;  // image file name, e.g. "view_003.png"
    ibr::Camera camera;  // the pinhole part
    bool onPath = true;  // test views: between input views on the walk, else free viewpoint
    ibr::Lens lens;      // the distortion its photo is taken through (none by default)
};

ibr::Intrinsics synthIntrinsics(const CameraRecipe& recipe, int width, int height);

std::vector<SynthView> makeInputViews(const CameraRecipe& recipe, const ibr::Intrinsics& k,
                                      int count, uint64_t seed);
// First half (rounded up) on the path, the rest off it.
std::vector<SynthView> makeTestViews(const CameraRecipe& recipe, const ibr::Intrinsics& k,
                                     int count, uint64_t seed);

}  // namespace tessera::synth
