#pragma once
// Stage 7 of the bake: everything into one scene package — per view the camera, the colour
// image, the label map, all three methods' data for every superpixel (so the runtime can
// force any single method), the labels, the depth samples, the warp meshes and the
// per-target likelihood terms; per scene the metadata and the label statistics.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <span>
#include <vector>

#include "import/CaptureImport.h"
#include "stages/Geometry.h"
#include "stages/Selection.h"
#include "stages/Superpixels.h"
#include "tessera/core/Result.h"
#include "tessera/format/PackageWriter.h"

namespace tessera::baker {

struct PackInput {
    const InputView* view = nullptr;
    const cv::Mat* image = nullptr;  // the view's baked image (null: view->image)
    const SuperpixelResult* superpixels = nullptr;
    const ViewGeometry* geometry = nullptr;
    const ViewSelection* selection = nullptr;
};

// The package content of one view.
Result<format::ViewContent> packView(const PackInput& input);

// The metadata JSON: baker version, options, source, views and the held-out cameras.
nlohmann::json packageMetadata(const Capture& capture, const nlohmann::json& options);

// Assembles and writes the package atomically; returns its size in bytes.
Result<uint64_t> writePackage(const std::filesystem::path& path, const Capture& capture,
                              std::span<const PackInput> views, const nlohmann::json& options);


}  // namespace tessera::baker
