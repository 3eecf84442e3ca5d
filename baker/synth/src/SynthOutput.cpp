#include "synth/SynthOutput.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstring>

#include "synth/SceneRecipe.h"
#include "tessera/core/FileIO.h"

namespace tessera::synth {
namespace {

Status encodeAndWrite(const std::filesystem::path& path, const std::string& ext,
                      const cv::Mat& image, const std::vector<int>& params) {
    std::vector<uchar> bytes;
    try {
        if (!cv::imencode(ext, image, bytes, params))
            return makeError("{}: could not encode the image", path.string());
    } catch (const cv::Exception& e) {
        return makeError("{}: could not encode the image: {}", path.string(), e.what());
    }
    return writeFileAtomic(path, std::as_bytes(std::span(bytes.data(), bytes.size())));
}

}  // namespace

Status writeColourPng(const std::filesystem::path& path, const ViewRender& r) {
    cv::Mat bgr(r.height, r.width, CV_8UC3);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const size_t i =
                (static_cast<size_t>(y) * static_cast<size_t>(r.width) + static_cast<size_t>(x)) *
                3;
            bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(r.rgb[i + 2], r.rgb[i + 1], r.rgb[i]);
        }
    return encodeAndWrite(path, ".png", bgr, {cv::IMWRITE_PNG_COMPRESSION, 6});
}

Status writeClassPng(const std::filesystem::path& path, const ViewRender& r) {
    cv::Mat classes(r.height, r.width, CV_8UC1);
    std::memcpy(classes.data, r.classes.data(), r.classes.size());
    return encodeAndWrite(path, ".png", classes, {cv::IMWRITE_PNG_COMPRESSION, 9});
}

Status writeDepthTiff(const std::filesystem::path& path, const ViewRender& r) {
    cv::Mat depth(r.height, r.width, CV_32FC1);
    std::memcpy(depth.data, r.depth.data(), r.depth.size() * sizeof(float));
    return encodeAndWrite(path, ".tiff", depth, {});
}

std::string groundTruthReadme() {
    std::string classes;
    for (int c = 0; c < kSurfaceClassCount; ++c)
        classes += fmt::format("| {} | {} |\n", c, surfaceClassName(static_cast<SurfaceClass>(c)));
    return fmt::format(
        "# Ground truth of a synthetic Tessera capture\n\n"
        "Written by `tessera-bake synth`; see `capture.json` for the recipe, seed and options.\n\n"
        "- `sparse/` (COLMAP text, no points): the held-out test cameras. The first half of\n"
        "  them lie on the input path, between input views (interpolation); the others are\n"
        "  off it, stepped forward or back and turned (free viewpoint). `capture.json` lists\n"
        "  which is which.\n"
        "- `images/<name>.png`: the ground-truth colour image of each test camera, rendered\n"
        "  like the inputs (same anti-aliasing).\n"
        "- `depth/<name>.tiff`: for every view, input and test, a 32-bit float camera-z depth\n"
        "  (metres, COLMAP camera frame) per pixel, traced through the pixel centre.\n"
        "  **Sky is 0** (the background is infinitely far).\n"
        "- `classes/<name>.png`: for every view, an 8-bit class id per pixel (pixel centre):\n\n"
        "| id | class |\n|---|---|\n{}\n"
        "- `outliers.txt`: ids of the points in `../sparse/points3D.txt` that were moved off\n"
        "  their surface on purpose (gross outliers, about 1.5 %).\n\n"
        "The sparse point cloud imitates multi-view stereo, not the truth: points only where\n"
        "the image is textured and the material is reconstructable (none on foliage, the\n"
        "glossy car or the sky, few on plain plaster), seen un-occluded by at least two input\n"
        "views, with a small 3D perturbation and {} px observation noise (Gaussian truncated at 3 "
        "sigma).\n",
        classes, "about 0.4");
}

}  // namespace tessera::synth
