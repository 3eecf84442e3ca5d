#include "ImageInput.h"

#include <stb_image.h>

#include <memory>

namespace tessera::app {

Result<eval::Image> readImage(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return makeError("{}: no such image file", path.string());
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> data(
        stbi_load(path.string().c_str(), &w, &h, &channels, 4), stbi_image_free);
    if (!data)
        return makeError("{}: cannot decode the image: {}", path.string(), stbi_failure_reason());
    const size_t bytes = static_cast<size_t>(w) * static_cast<size_t>(h) * 4;
    return eval::Image(w, h, std::vector<uint8_t>(data.get(), data.get() + bytes));
}

}  // namespace tessera::app
