#include "capture/ColmapStages.h"

#include <fmt/format.h>

#include <regex>

namespace tessera::capture {

namespace {

std::vector<std::string> common(const ColmapSettings& s) {
    return {"--database_path", s.database};
}

}  // namespace

std::vector<std::string> featureExtractorArgs(const ColmapSettings& s) {
    std::vector<std::string> a{"colmap", "feature_extractor", "--image_path", s.images};
    for (auto& c : common(s)) a.push_back(c);
    a.insert(a.end(), {"--SiftExtraction.use_gpu", "0", "--SiftExtraction.num_threads",
                       std::to_string(s.threads), "--SiftExtraction.max_num_features",
                       std::to_string(s.maxFeatures), "--ImageReader.camera_model", s.cameraModel,
                       "--ImageReader.single_camera", s.singleCamera ? "1" : "0"});
    if (s.singleCamera && s.focalPixels && s.cameraModel == "SIMPLE_RADIAL") {
        // SIMPLE_RADIAL: f, cx, cy, k. COLMAP refines them; this is the starting point.
        a.insert(a.end(), {"--ImageReader.camera_params",
                           fmt::format("{:.3f},{:.3f},{:.3f},0", *s.focalPixels, s.width / 2.0,
                                       s.height / 2.0)});
    }
    return a;
}

std::vector<std::string> matcherArgs(const ColmapSettings& s) {
    std::vector<std::string> a{"colmap"};
    switch (s.matcher) {
        case Matcher::Exhaustive: a.push_back("exhaustive_matcher"); break;
        case Matcher::Sequential: a.push_back("sequential_matcher"); break;
        case Matcher::Spatial: a.push_back("spatial_matcher"); break;
    }
    for (auto& c : common(s)) a.push_back(c);
    a.insert(a.end(), {"--SiftMatching.use_gpu", "0", "--SiftMatching.num_threads",
                       std::to_string(s.threads)});
    if (s.matcher == Matcher::Sequential) {
        a.insert(a.end(), {"--SequentialMatching.overlap", std::to_string(s.sequentialOverlap),
                           "--SequentialMatching.loop_detection", s.vocabTree.empty() ? "0" : "1"});
        if (!s.vocabTree.empty())
            a.insert(a.end(), {"--SequentialMatching.vocab_tree_path", s.vocabTree});
    }
    return a;
}

std::vector<std::string> mapperArgs(const ColmapSettings& s) {
    std::vector<std::string> a{"colmap", "mapper", "--image_path", s.images};
    for (auto& c : common(s)) a.push_back(c);
    a.insert(a.end(), {"--output_path", s.sparseOut, "--Mapper.num_threads",
                       std::to_string(s.threads), "--Mapper.min_model_size",
                       std::to_string(s.minModelSize)});
    return a;
}

Matcher defaultMatcher(size_t photos) {
    return photos <= 60 ? Matcher::Exhaustive : Matcher::Sequential;
}

std::optional<Matcher> matcherFromName(const std::string& name) {
    if (name == "exhaustive") return Matcher::Exhaustive;
    if (name == "sequential") return Matcher::Sequential;
    if (name == "spatial") return Matcher::Spatial;
    return std::nullopt;
}

std::optional<StageProgress> parseProgressLine(const std::string& line) {
    static const std::regex block(R"(Matching block \[(\d+)/(\d+), (\d+)/(\d+)\])");
    static const std::regex counted(R"((Processed file|Matching image|Processing image) \[(\d+)/(\d+)\])");
    static const std::regex registering(R"(Registering image #\d+ \((\d+)\))");
    std::smatch m;
    if (std::regex_search(line, m, block)) {
        const unsigned long i = std::stoul(m[1]), n = std::stoul(m[2]), j = std::stoul(m[3]);
        return StageProgress{(i - 1) * n + j, n * n};
    }
    if (std::regex_search(line, m, counted))
        return StageProgress{std::stoul(m[2]), std::stoul(m[3])};
    if (std::regex_search(line, m, registering)) return StageProgress{std::stoul(m[1]), 0};
    return std::nullopt;
}

}  // namespace tessera::capture
