#pragma once
// The photos of a capture: listed from a folder (JPEG, PNG, TIFF, sorted by name) and put
// into CAPTURE/images/, copied as they are or downscaled so that the long side is at most
// --max-size pixels, with the EXIF focal length of each read from the original.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::capture {

struct Photo {
    std::string name;                  // file name in CAPTURE/images/
    std::filesystem::path source;
    int width = 0, height = 0;         // as written to CAPTURE/images/
    std::optional<double> focalPixels; // EXIF, at that size
};

// Image files directly inside `dir`, sorted by name. Errors: not a folder.
Result<std::vector<std::filesystem::path>> listPhotos(const std::filesystem::path& dir);

// Writes every photo to imagesDir (atomically; downscaled with INTER_AREA when maxSize > 0
// and the photo is larger). Errors name an unreadable photo.
Result<std::vector<Photo>> preparePhotos(const std::vector<std::filesystem::path>& photos,
                                         const std::filesystem::path& imagesDir, int maxSize);

}  // namespace tessera::capture
