#pragma once
// Helpers for the bake pipeline tests: scratch folders, a tiny hand-made capture, and a
// shared small synthetic capture (rendered once per test process).

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>

#include "colmap/ColmapModel.h"
#include "support/SynthTestCapture.h"

namespace tessera::pipeline_test {

inline std::filesystem::path scratch(const std::string& name) {
    auto dir = std::filesystem::path(TESSERA_TEST_OUTPUT_DIR) / "pipeline" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// A capture of `views` 64x48 textured images seeing a plane, PINHOLE camera.
inline std::filesystem::path makeTinyCapture(const std::string& name, int views = 3) {
    namespace fs = std::filesystem;
    fs::path dir = scratch(name);
    fs::create_directories(dir / "images");
    colmap::Model model;
    colmap::Camera cam;
    cam.id = 1;
    cam.model = colmap::CameraModel::Pinhole;
    cam.width = 64;
    cam.height = 48;
    cam.params = {60, 60, 32, 24};
    model.cameras[1] = cam;
    for (int v = 0; v < views; ++v) {
        colmap::Image image;
        image.id = static_cast<uint32_t>(v + 1);
        image.cameraId = 1;
        image.name = "img" + std::to_string(v) + ".png";
        image.translation = Eigen::Vector3d(-0.1 * v, 0, 0);
        model.images[image.id] = image;
        cv::Mat pixels(48, 64, CV_8UC3);
        cv::randu(pixels, 0, 255);
        cv::imwrite((dir / "images" / image.name).string(), pixels);
    }
    fs::create_directories(dir / "sparse");
    auto status = colmap::writeModel(model, dir / "sparse", colmap::ModelFormat::Text);
    if (!status) throw std::runtime_error(status.error().message);
    return dir;
}

// A small synthetic street (8 input + 3 test views, 480x320), made once per process.
inline const std::filesystem::path& smallSyntheticCapture() {
    static const std::filesystem::path dir = [] {
        auto capture = test::synthTestCapture(
            {.views = 8, .testViews = 3, .width = 480, .height = 320, .samples = 2, .seed = 1},
            test::processFolder("pipeline", "synthetic"));
        if (!capture) throw std::runtime_error(capture.error().message);
        return *capture;
    }();
    return dir;
}

}  // namespace tessera::pipeline_test
