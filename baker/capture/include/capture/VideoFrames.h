#pragma once
// Video input for `tessera-bake capture`: large captures come as phone or drone video. Each
// video's frames are extracted by ffmpeg at `frameRate * sharpestOf` frames per second, and
// of every window of `sharpestOf` consecutive frames the sharpest (largest variance of the
// Laplacian: motion blur and defocus flatten it) is kept -- a video frame every 1/frameRate
// seconds, chosen to be a good photo. The kept frames, named VIDEO-STEM_NNNNNN.jpg in time
// order, then go through the photo pipeline with COLMAP's sequential matcher.

#include <filesystem>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::capture {

struct VideoOptions {
    double frameRate = 2.0;  // frames kept per second of video
    int sharpestOf = 3;      // candidates per kept frame
};

// True for the extensions of common video containers (.mp4, .mov, .m4v, .mkv, .avi, .webm,
// .mts, .m2ts), in any case.
bool isVideoFile(const std::filesystem::path& path);

// The videos an input names: the file itself when it is a video, else the videos directly
// inside the folder, sorted by name (empty when there are none).
Result<std::vector<std::filesystem::path>> listVideos(const std::filesystem::path& input);

// The sharpness of an image (variance of its Laplacian on grey levels); errors name the file.
Result<double> sharpness(const std::filesystem::path& image);

// Of each run of `sharpestOf` consecutive scores, the index of the largest (the first on a
// tie); a shorter last run counts too.
std::vector<size_t> sharpestOfEach(const std::vector<double>& scores, int sharpestOf);

// Extracts every video's frames into `workDir` (one folder per video; ffmpeg, with a progress
// bar per video and its output in `log`), keeps the sharpest of each window and returns
// their paths, video by video in time order. Errors: ffmpeg missing, a video it cannot read
// (the file is named), a video without frames.
Result<std::vector<std::filesystem::path>> extractSharpFrames(
    const std::vector<std::filesystem::path>& videos, const std::filesystem::path& workDir,
    const VideoOptions& options, const std::filesystem::path& log);

}  // namespace tessera::capture
