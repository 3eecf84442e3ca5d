#pragma once
// The COLMAP command lines of a capture (feature extraction, matching, mapping; CPU only),
// and the parsing of COLMAP's log lines into progress for each stage.

#include <optional>
#include <string>
#include <vector>

namespace tessera::capture {

enum class Matcher { Exhaustive, Sequential, Spatial };

struct ColmapSettings {
    std::string database;        // CAPTURE/colmap/database.db
    std::string images;          // CAPTURE/images
    std::string sparseOut;       // CAPTURE/colmap/sparse (models 0, 1, ...)
    int threads = 2;
    int maxFeatures = 8192;
    bool singleCamera = true;
    std::string cameraModel = "SIMPLE_RADIAL";
    std::optional<double> focalPixels;  // initial focal length (EXIF), single camera only
    int width = 0, height = 0;          // of that camera, for the principal point
    Matcher matcher = Matcher::Exhaustive;
    int sequentialOverlap = 10;
    // Sequential matching closes loops (revisited places) with this vocabulary tree (a
    // COLMAP .bin file); empty: no loop detection.
    std::string vocabTree;
    int minModelSize = 3;
};

std::vector<std::string> featureExtractorArgs(const ColmapSettings& s);
std::vector<std::string> matcherArgs(const ColmapSettings& s);
std::vector<std::string> mapperArgs(const ColmapSettings& s);

// Exhaustive for up to 60 photos (every pair), sequential beyond (consecutive photos with
// quadratic overlap; needs no vocabulary tree).
Matcher defaultMatcher(size_t photos);
std::optional<Matcher> matcherFromName(const std::string& name);

// Steps done out of `total` as reported by a COLMAP log line ("Processed file [3/8]",
// "Matching block [1/2, 2/2]", "Matching image [4/8]"; the mapper's "Registering image #5
// (4)" gives the registered count with total 0), or nullopt for other lines.
struct StageProgress {
    unsigned long done = 0;
    unsigned long total = 0;
};
std::optional<StageProgress> parseProgressLine(const std::string& line);

}  // namespace tessera::capture
