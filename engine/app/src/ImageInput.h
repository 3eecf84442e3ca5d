#pragma once
// Photos into tessera-view: the held-out reference images of --eval (PNG or JPEG, read
// with stb_image into RGBA8).

#include <filesystem>

#include "tessera/core/Result.h"
#include "tessera/eval/Image.h"

namespace tessera::app {

// Errors name the file and say why it could not be decoded.
Result<eval::Image> readImage(const std::filesystem::path& path);

}  // namespace tessera::app
