#include "PhotoSet.h"
#include "import/ImageFile.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "ExifFocal.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"

namespace tessera::capture {

namespace fs = std::filesystem;

namespace {

bool isPhoto(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".tif" || ext == ".tiff";
}

Result<Photo> preparePhoto(const fs::path& source, const fs::path& imagesDir, int maxSize) {
    Photo photo;
    photo.source = source;
    photo.name = source.filename().string();
    // Header checked before decoding, truncated JPEGs refused (ImageFile.h).
    TESSERA_TRY(const cv::Mat image, baker::readColourImage(source, {}));
    const int longSide = std::max(image.cols, image.rows);
    const fs::path target = imagesDir / photo.name;
    if (maxSize > 0 && longSide > maxSize) {
        const double s = static_cast<double>(maxSize) / longSide;
        cv::Mat small;
        cv::resize(image, small,
                   cv::Size(std::max(1, static_cast<int>(std::lround(image.cols * s))),
                            std::max(1, static_cast<int>(std::lround(image.rows * s)))),
                   0, 0, cv::INTER_AREA);
        std::vector<uchar> encoded;
        if (!cv::imencode(source.extension().string(), small, encoded, {cv::IMWRITE_JPEG_QUALITY, 95}))
            return makeError("{}: cannot encode the downscaled copy", source.string());
        TESSERA_CHECK(writeFileAtomic(target, std::as_bytes(std::span(encoded.data(), encoded.size()))));
        photo.width = small.cols;
        photo.height = small.rows;
    } else {
        TESSERA_TRY(auto bytes, readFile(source));
        TESSERA_CHECK(writeFileAtomic(target, bytes));
        photo.width = image.cols;
        photo.height = image.rows;
    }
    photo.focalPixels = exifFocalPixels(source, photo.width, photo.height);
    return photo;
}

}  // namespace

Result<std::vector<fs::path>> listPhotos(const fs::path& dir) {
    if (!fs::is_directory(dir)) return makeError("{}: not a folder of photos", dir.string());
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file() && isPhoto(entry.path())) out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

Result<std::vector<Photo>> preparePhotos(const std::vector<fs::path>& photos,
                                         const fs::path& imagesDir, int maxSize) {
    std::error_code ec;
    fs::create_directories(imagesDir, ec);
    if (ec) return makeError("{}: cannot create folder: {}", imagesDir.string(), ec.message());
    std::vector<std::optional<Result<Photo>>> results(photos.size());
    {
        Progress progress(maxSize > 0 ? "capture: downscale photos" : "capture: copy photos",
                          photos.size(), "photos");
        tbb::parallel_for(size_t{0}, photos.size(), [&](size_t i) {
            results[i].emplace(preparePhoto(photos[i], imagesDir, maxSize));
            progress.advance();
        });
    }
    std::vector<Photo> out;
    for (auto& r : results) {
        if (!r->ok()) return r->error();
        out.push_back(std::move(*r).value());
    }
    return out;
}

}  // namespace tessera::capture
