#pragma once
// `tessera-bake capture`: a folder of photos -> a calibrated capture (images/, sparse/) by
// running the COLMAP command-line tool (CPU): feature extraction, matching, mapping. COLMAP's
// output goes to CAPTURE/colmap/colmap.log; its working files stay in CAPTURE/colmap/.

#include <filesystem>
#include <string>
#include <vector>

#include "capture/VideoFrames.h"
#include "tessera/core/Result.h"

namespace tessera::capture {

struct CaptureOptions {
    std::filesystem::path photos;  // a folder of photos, a video, or a folder of videos
    std::filesystem::path out;
    int maxSize = 0;            // downscale so the long side is at most this (0: keep)
    std::string matcher = "auto";  // auto, exhaustive, sequential, spatial (needs GPS EXIF)
    int threads = 2;
    int maxFeatures = 8192;
    bool singleCamera = true;   // every photo from the same camera and zoom
    bool allowPartial = false;  // continue with the largest model when some photos fail
    int minImages = 3;
    VideoOptions video;          // how frames are taken from videos
    std::filesystem::path vocabTree;  // loop detection for sequential matching (optional)
};

struct CaptureSummary {
    size_t photos = 0;         // photos, or frames kept from the videos
    size_t videos = 0;
    size_t registered = 0;
    std::vector<std::string> unregistered;
    size_t models = 0;         // models COLMAP made (the largest is kept)
    size_t points = 0;
    double meanReprojectionError = 0;    // recomputed from the kept model, pixels
    double medianReprojectionError = 0;
    bool exifFocal = false;    // an EXIF focal length seeded the camera
    double seconds = 0;
    std::filesystem::path log;
};

Result<CaptureSummary> runCapture(const CaptureOptions& options);

}  // namespace tessera::capture
