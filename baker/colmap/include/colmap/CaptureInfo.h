#pragma once
// What a capture folder holds: images/, a COLMAP model in sparse/ (or sparse/0/), and for
// synthetic captures gt/ (held-out test cameras as a COLMAP model, their images, depth maps).
// Used by `tessera-bake capture-info`.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "colmap/ColmapModel.h"
#include "colmap/ModelStats.h"

namespace tessera::colmap {

struct GroundTruthInfo {
    bool present = false;
    bool hasModel = false;
    size_t testCameras = 0;  // images in gt/sparse (or gt/sparse/0)
    size_t imageFiles = 0;   // files in gt/images
    size_t depthMaps = 0;    // files in gt/depth* folders
};

struct CaptureInfo {
    std::filesystem::path root;
    std::filesystem::path modelDir;  // the folder the model was read from
    ModelFormat format = ModelFormat::Text;
    Model model;
    ModelStats stats;
    size_t imageFiles = 0;             // files in images/
    size_t registeredWithoutFile = 0;  // model images whose file is not in images/
    GroundTruthInfo groundTruth;
};

// Reads and checks the capture; errors name the file or folder at fault.
Result<CaptureInfo> inspectCapture(const std::filesystem::path& capture);

std::string captureInfoText(const CaptureInfo& info);
nlohmann::json captureInfoJson(const CaptureInfo& info);

}  // namespace tessera::colmap
