#pragma once
// Stage 1 of the bake: a capture folder (images/, sparse/, optional dense points, optional
// gt/) becomes undistorted pinhole views with their point observations, plus the held-out
// cameras kept out of the bake for evaluation.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "colmap/ColmapModel.h"
#include "import/DenseVisibility.h"
#include "import/ImageFile.h"
#include "import/ObservationStore.h"
#include "import/PointObservation.h"
#include "tessera/core/Result.h"
#include "tessera/ibr/Camera.h"
#include "tessera/ibr/Lens.h"

namespace tessera::baker {

// What it takes to (re)load a view's image: the photo and the model camera it is undistorted
// from, at the baked scale.
struct ImageSource {
    colmap::Camera camera;
    double scale = 1.0;
    uint64_t maxPixels = kDefaultMaxImagePixels;
};

struct InputView {
    std::string name;                  // image name as in the model ("0003.jpg")
    std::filesystem::path imagePath;   // where it was read from
    cv::Mat image;                     // CV_8UC3 BGR, undistorted, resized (empty until loaded)
    ibr::Camera camera;                // pinhole, matching `image`
    // In memory (ImportOptions::loadObservations), or else in the capture's observation
    // file: loadObservations() reads them either way.
    std::vector<PointObservation> observations;
    std::shared_ptr<const ObservationStore> observationStore;
    size_t observationRecord = 0;
    ImageSource source;
    uint32_t modelIndex = 0;  // of its image among the model's, sorted by id (the .vis numbering)
};

// A camera kept out of the bake; its photo is the ground truth for evaluation.
struct HeldOutView {
    std::string name;
    std::filesystem::path imagePath;   // absolute path of the reference photo
    ibr::Camera camera;                // pinhole, at the baked image scale
    // The photo's own lens and pinhole part (at the baked image scale), where its model has
    // distortion: the evaluation resamples a render of `camera` onto the photo's pixels.
    ibr::Lens lens;
    ibr::Intrinsics photo;
};

struct Capture {
    std::filesystem::path root;
    std::vector<InputView> views;      // sorted by name
    std::vector<HeldOutView> heldOut;  // sorted by name
    uint64_t pointCount = 0;           // 3D points with at least one baked observation
    uint64_t modelPoints = 0;          // 3D points in the sparse model
    bool hasGroundTruth = false;       // a synthetic capture's gt/ folder
    // Per view, its exposure relative to the capture's (R, G, B; pipeline/Exposure.h), set by
    // the bake; empty: not estimated, and the package says nothing of it.
    std::vector<std::array<float, 3>> exposure;
};

struct ImportOptions {
    // Downscale so that the long side is at most this many pixels (0: keep the size).
    int maxSize = 0;
    // "none", "every8" (every 8th image sorted by name, starting with the first), or a
    // comma-separated list of image names.
    std::string holdout = "none";
    // Bake at most this many views (0: all), evenly spaced in name order after the holdout:
    // for quick previews and tests.
    int maxViews = 0;
    // Optional dense points: a PLY with x, y, z and a COLMAP-style .vis file beside it
    // (`points.ply.vis`). Empty: look for dense/points.ply, then dense/fused.ply.
    std::filesystem::path densePoints;
    bool useDense = true;
    // Dense points also observed by the baked views where they are the front surface and
    // have the photo's colour, beyond the views their .vis lists (pipeline/DenseVisibility.h).
    DenseVisibilityOptions denseVisibility;
    // Observations farther than this from the point's projection are dropped (pixels at the
    // original image size).
    double maxReprojectionError = 4.0;
    // A camera or photo larger than this is refused before anything is decoded.
    uint64_t maxImagePixels = kDefaultMaxImagePixels;
    // A baked view must be at least this many pixels on each side (the bake sets it to the
    // superpixel size: smaller images have no superpixels to cut).
    int minImageSide = 1;
    // Decode every view's image at import. Off: cameras and observations only; the caller
    // loads the images it needs with loadImages() (a shard's views and their neighbours).
    bool loadImages = true;
    // Keep every view's observations in InputView::observations. Off: they stay in a
    // temporary file and loadObservations() reads a view's when it is needed, so that the
    // capture's memory does not grow with its observations.
    bool loadObservations = true;
};

// Reads and validates the capture. Errors name the file (and line) and what is wrong.
// Safe for untrusted input. The sparse model is read one record at a time (colmap/ModelScan.h):
// what the import holds does not grow with the model, beyond one small record per image
// (and the dense points, when there are any). The model's tracks are not read beyond their
// syntax: the bake reads the images' observations.
Result<Capture> importCapture(const std::filesystem::path& dir, const ImportOptions& options);

// Decodes (undistorted, resized) the images of the given views of a capture imported
// without them, in parallel with a progress bar; errors name the photo, the first in view
// order wins.
Status loadImages(Capture& capture, std::span<const size_t> views);

// A view's point observations (sparse, then dense), from memory or the observation file.
Result<std::vector<PointObservation>> loadObservations(const InputView& view);

// One view's image, decoded from its photo (undistorted, resized), for a bake that loads
// images when a view needs them. Errors name the photo.
Result<cv::Mat> loadImage(const InputView& view);

// The names of the views held out by a --holdout policy, or an error for an unknown name.
Result<std::vector<std::string>> heldOutNames(const std::vector<std::string>& sortedNames,
                                              const std::string& policy);

}  // namespace tessera::baker
