#pragma once
// The held-out cameras a package records in its metadata ("test_cameras"), with their
// reference photos: what --eval and --camera-of render.

#include <filesystem>
#include <string>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/format/PackageReader.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Lens.h"

namespace tessera::frame {

// A held-out camera recorded in the package metadata, with its reference photo.
struct TestCamera {
    std::string name;
    std::filesystem::path image;
    // The photo's path in the capture folder the package was baked from ("images/x.jpg"),
    // for finding it when that folder has moved; its file name when it lay elsewhere.
    std::filesystem::path inCapture;
    ibr::Camera camera;  // pinhole: what is rendered
    // The photo's own lens and pinhole part, where it was taken through a lens with
    // distortion (lens.isPinhole() otherwise): a render of `camera` is resampled onto the
    // photo's pixels before it is compared with it.
    ibr::Lens lens;
    ibr::Intrinsics photo;
};

// The package's held-out cameras, none when it records none. Errors name the package and
// the camera (a bad pose, intrinsics or lens).
Result<std::vector<TestCamera>> testCamerasOf(const format::PackageReader& reader);

}  // namespace tessera::frame
