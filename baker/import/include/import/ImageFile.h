#pragma once
// Reading a capture's photos safely. The header (format, size, channels, bit depth) is read
// first and checked against what the photo must be (its camera's size, a pixel limit) before
// anything is decoded, so that a 100 KB PNG that claims 30000x30000 pixels is refused in
// microseconds instead of allocating gigabytes. A JPEG is then decoded once by libjpeg with
// its warnings as errors: libjpeg only *warns* about a truncated or corrupt file and fills
// the missing part with grey, which OpenCV (and so a bake) would take as a photo.

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "tessera/core/Result.h"

namespace tessera::baker {

// The default bound on one photo's pixels: above any camera's photos (a 100-megapixel
// medium-format back), below what a decompression bomb claims. --max-image-pixels raises it.
inline constexpr uint64_t kDefaultMaxImagePixels = 150'000'000;

struct ImageHeader {
    std::string format;  // "JPEG" or "PNG" ("" for TIFF, whose header is not read here)
    uint32_t width = 0;
    uint32_t height = 0;
    int channels = 0;
    bool sixteenBit = false;
    uint64_t pixels() const { return uint64_t{width} * height; }
};

// The header of a photo held in memory, without decoding its pixels: a JPEG's by libjpeg,
// a PNG's IHDR chunk. `where` names the file in errors. Photos are JPEG, PNG or TIFF (what
// `capture` takes); anything else is an error. A TIFF gives an empty `format` and zero size:
// it is checked after decoding (OpenCV's own limit of 2^30 pixels bounds that decode).
Result<ImageHeader> readImageHeader(std::span<const std::byte> bytes, const std::string& where);

struct ImageExpectations {
    std::optional<uint32_t> width, height;  // the camera's size, if known
    uint64_t maxPixels = kDefaultMaxImagePixels;
};

// Reads, checks and decodes a colour photo (CV_8UC3, BGR): the header against `expect`,
// a JPEG's whole entropy-coded data by libjpeg (truncation and corruption are errors), and
// any decoder failure an error naming the file. Never throws.
Result<cv::Mat> readColourImage(const std::filesystem::path& path, const ImageExpectations& expect);

// The same checks on bytes in memory (fuzzing, tests).
Result<cv::Mat> decodeColourImage(std::span<const std::byte> bytes, const std::string& where,
                                  const ImageExpectations& expect);

}  // namespace tessera::baker
