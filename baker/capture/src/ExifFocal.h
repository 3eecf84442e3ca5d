#pragma once
// The focal length of a photo in pixels from its EXIF data (libexif): the 35 mm equivalent
// focal length when present, else the focal length in millimetres with the focal-plane
// resolution. Used as COLMAP's initial focal length when photos are downscaled (the copies
// carry no EXIF).

#include <filesystem>
#include <optional>

namespace tessera::capture {

// Focal length in pixels for an image of `width` x `height` pixels (the size the photo is
// used at); nullopt when the file has no usable EXIF focal length.
std::optional<double> exifFocalPixels(const std::filesystem::path& photo, int width, int height);

}  // namespace tessera::capture
