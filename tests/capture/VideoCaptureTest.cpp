// Video input for `tessera-bake capture`: the sharpest frame of each window is kept, a video
// made from the synthetic street's frames calibrates with the sequential matcher, and bad
// videos are errors that name the file. Skipped (with a message) where ffmpeg or COLMAP is
// absent.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "capture/CaptureRun.h"
#include "capture/VideoFrames.h"
#include "colmap/ColmapModel.h"
#include "synth/SynthCapture.h"
#include "tessera/core/Progress.h"

namespace fs = std::filesystem;
using namespace tessera::capture;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "capture-video" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

bool haveFfmpeg() { return std::system("command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null") == 0; }

// Encodes the PNGs frame_%03d.png of `dir` as an H.264 MP4 at `fps` (nearly lossless).
void encode(const fs::path& dir, const std::string& pattern, int fps, const fs::path& video) {
    const std::string cmd = fmt::format(
        "ffmpeg -loglevel error -y -framerate {} -i '{}' -c:v libx264 -pix_fmt yuv420p -crf 10 '{}'",
        fps, (dir / pattern).string(), video.string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

}  // namespace

TEST(VideoFrames, SharpestOfEachWindow) {
    EXPECT_EQ(sharpestOfEach({1, 5, 2, 9, 3, 3, 7}, 2), (std::vector<size_t>{1, 3, 4, 6}));
    EXPECT_EQ(sharpestOfEach({4, 4, 1}, 3), (std::vector<size_t>{0}));
    EXPECT_EQ(sharpestOfEach({1, 2, 3}, 1), (std::vector<size_t>{0, 1, 2}));
    EXPECT_TRUE(sharpestOfEach({}, 3).empty());
    EXPECT_TRUE(isVideoFile("a/walk.MP4"));
    EXPECT_TRUE(isVideoFile("x.mov"));
    EXPECT_FALSE(isVideoFile("x.jpg"));
}

// Every other frame blurred (as motion blur does): only sharp frames are kept.
TEST(VideoFrames, KeepsTheSharpFramesOfABlurryVideo) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg is not installed (scripts/setup)";
    tessera::Progress::setQuiet(true);
    const fs::path dir = scratch("blurry");
    cv::Mat texture(120, 160, CV_8UC3);
    cv::randu(texture, 0, 255);
    cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
    for (int i = 0; i < 20; ++i) {
        cv::Mat frame;
        cv::Mat shifted = texture(cv::Rect(0, 0, 160, 120)).clone();
        cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, i, 0, 1, 0);
        cv::warpAffine(shifted, frame, shift, shifted.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
        if (i % 2 == 1) cv::GaussianBlur(frame, frame, cv::Size(0, 0), 3.0);
        cv::imwrite((dir / fmt::format("frame_{:03d}.png", i)).string(), frame);
    }
    encode(dir, "frame_%03d.png", 10, dir / "walk.mp4");
    VideoOptions options;
    options.frameRate = 5;  // 10 candidates per second: every frame, in pairs
    options.sharpestOf = 2;
    auto kept = extractSharpFrames({dir / "walk.mp4"}, dir / "work", options, dir / "log.txt");
    ASSERT_TRUE(kept.ok()) << kept.error().message;
    EXPECT_GE(kept->size(), 9u);
    EXPECT_LE(kept->size(), 11u);
    // A sharp frame's Laplacian varies many times more than a blurred one's.
    std::vector<double> all;
    for (const auto& entry : fs::directory_iterator(kept->front().parent_path()))
        all.push_back(*sharpness(entry.path()));
    std::sort(all.begin(), all.end());
    const double threshold = std::sqrt(all.front() * all.back());
    for (const fs::path& frame : *kept) EXPECT_GT(*sharpness(frame), threshold) << frame;
    EXPECT_EQ(kept->front().filename().string().rfind("walk_", 0), 0u) << kept->front();
}

TEST(VideoFrames, BadVideosAreNamed) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg is not installed (scripts/setup)";
    tessera::Progress::setQuiet(true);
    const fs::path dir = scratch("bad");
    std::ofstream(dir / "broken.mp4") << "this is not a video at all";
    auto broken = extractSharpFrames({dir / "broken.mp4"}, dir / "work", {}, dir / "log.txt");
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().message.find("broken.mp4"), std::string::npos) << broken.error().message;

    auto notVideo = listVideos(dir / "log.txt");
    ASSERT_FALSE(notVideo.ok());
    EXPECT_NE(notVideo.error().message.find("log.txt"), std::string::npos);
    VideoOptions zero;
    zero.frameRate = 0;
    EXPECT_FALSE(extractSharpFrames({dir / "broken.mp4"}, dir / "work", zero, dir / "log.txt").ok());

    // A folder of both photos and videos is refused before anything is written.
    std::ofstream(dir / "photo.jpg") << "x";
    CaptureOptions mixed;
    mixed.photos = dir;
    mixed.out = dir / "capture";
    auto r = runCapture(mixed);
    ASSERT_FALSE(r.ok());
    if (fs::exists("/usr/bin/colmap")) {
        EXPECT_NE(r.error().message.find("both photos and videos"), std::string::npos) << r.error().message;
        EXPECT_FALSE(fs::exists(dir / "capture"));
    }
}

// The synthetic street's 16 input views as a 2-second video: 8 frames kept (4 a second, the
// sharper of each pair) all register with the sequential matcher.
TEST(VideoCapture, AVideoOfTheSyntheticStreetCalibrates) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg is not installed (scripts/setup)";
    if (!fs::exists("/usr/bin/colmap")) GTEST_SKIP() << "colmap is not installed (scripts/setup)";
    tessera::Progress::setQuiet(true);
    const fs::path dir = scratch("street");
    tessera::synth::SynthOptions synth;
    synth.out = dir / "synth";
    synth.views = 16;
    synth.testViews = 0;
    synth.width = 480;
    synth.height = 320;
    synth.samples = 2;
    ASSERT_TRUE(tessera::synth::runSynth(synth).ok());
    encode(dir / "synth" / "images", "view_%03d.png", 8, dir / "street.mp4");

    const std::string cmd = fmt::format(
        "'{}/tessera-bake' -q capture '{}' --out '{}' --frame-rate 4 --sharpest-of 2 --threads 2",
        TESSERA_BIN_DIR, (dir / "street.mp4").string(), (dir / "capture").string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    auto model = tessera::colmap::readModel(dir / "capture" / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_EQ(model->images.size(), 8u);
    for (const auto& [id, image] : model->images) {
        EXPECT_EQ(image.name.rfind("street_", 0), 0u) << image.name;
        EXPECT_TRUE(fs::exists(dir / "capture" / "images" / image.name)) << image.name;
    }
    // The matcher was the sequential one (the log says so).
    std::ifstream log(dir / "capture" / "colmap" / "colmap.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("sequential"), std::string::npos);
}
