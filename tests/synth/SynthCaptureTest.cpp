// The synthetic capture: layout, a COLMAP model the project's reader accepts, points that
// reproject to their observations and agree with the ground-truth depth, few points on
// foliage/glossy/sky, determinism whatever the threads, and recipe errors naming the file.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "colmap/ColmapModel.h"
#include "synth/SynthCapture.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"
#include "tessera/ibr/Camera.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

synth::SynthOptions smallOptions(const fs::path& out, int threads) {
    synth::SynthOptions o;
    o.out = out;
    o.views = 4;
    o.testViews = 2;
    o.width = 192;
    o.height = 128;
    o.samples = 2;
    o.threads = threads;
    return o;
}

fs::path outputDir(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth" / name;
    fs::remove_all(dir);
    return dir;
}

class SynthCaptureTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        Progress::setQuiet(true);
        // One folder per process: ctest -j runs each test case in its own process.
        s_dir = outputDir(fmt::format("capture-{}", ::getpid()));
        auto result = synth::runSynth(smallOptions(s_dir, 2));
        ASSERT_TRUE(result.ok()) << result.error().message;
        s_summary = *result;
    }
    static void TearDownTestSuite() { fs::remove_all(s_dir); }
    static fs::path s_dir;
    static synth::SynthSummary s_summary;
};
fs::path SynthCaptureTest::s_dir;
synth::SynthSummary SynthCaptureTest::s_summary;

ibr::Camera cameraOf(const colmap::Model& m, const colmap::Image& image) {
    const colmap::Camera& c = m.cameras.at(image.cameraId);
    const ibr::Intrinsics k{c.params[0],
                            c.params[1],
                            c.params[2],
                            c.params[3],
                            static_cast<int>(c.width),
                            static_cast<int>(c.height)};
    return ibr::Camera::fromColmap(k, image.rotation, image.translation);
}

std::vector<fs::path> filesUnder(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir));
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST_F(SynthCaptureTest, WritesTheLayoutOfARealCapture) {
    for (const char* f : {"capture.json", "sparse/cameras.txt", "sparse/images.txt",
                          "sparse/points3D.txt", "gt/sparse/images.txt", "gt/README.md"})
        EXPECT_TRUE(fs::exists(s_dir / f)) << f;
    for (int i = 0; i < 4; ++i) {
        const std::string stem = fmt::format("view_{:03d}", i);
        EXPECT_TRUE(fs::exists(s_dir / "images" / (stem + ".png"))) << stem;
        EXPECT_TRUE(fs::exists(s_dir / "gt/depth" / (stem + ".tiff"))) << stem;
        EXPECT_TRUE(fs::exists(s_dir / "gt/classes" / (stem + ".png"))) << stem;
    }
    for (int i = 0; i < 2; ++i) {
        const std::string stem = fmt::format("test_{:03d}", i);
        EXPECT_TRUE(fs::exists(s_dir / "gt/images" / (stem + ".png"))) << stem;
        EXPECT_TRUE(fs::exists(s_dir / "gt/depth" / (stem + ".tiff"))) << stem;
        EXPECT_TRUE(fs::exists(s_dir / "gt/classes" / (stem + ".png"))) << stem;
    }
    const cv::Mat image =
        cv::imread((s_dir / "images/view_000.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(image.cols, 192);
    EXPECT_EQ(image.rows, 128);
    const cv::Mat depth =
        cv::imread((s_dir / "gt/depth/test_001.tiff").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(depth.type(), CV_32FC1);
}

TEST_F(SynthCaptureTest, ModelIsReadableWithTheExpectedCounts) {
    auto model = colmap::readModel(s_dir / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->cameras.size(), 1u);
    EXPECT_EQ(model->cameras.begin()->second.model, colmap::CameraModel::Pinhole);
    EXPECT_EQ(model->images.size(), 4u);
    EXPECT_EQ(model->points.size(), s_summary.points);
    EXPECT_GT(model->points.size(), 500u);
    auto gt = colmap::readModel(s_dir / "gt/sparse");
    ASSERT_TRUE(gt.ok()) << gt.error().message;
    EXPECT_EQ(gt->images.size(), 2u);
    EXPECT_TRUE(gt->points.empty());
}

TEST_F(SynthCaptureTest, PointsReprojectAndMatchTheGroundTruthDepth) {
    auto model = colmap::readModel(s_dir / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    std::map<uint32_t, cv::Mat> depths;
    for (const auto& [id, image] : model->images) {
        const fs::path stem = fs::path(image.name).stem();
        depths[id] = cv::imread((s_dir / "gt/depth" / (stem.string() + ".tiff")).string(),
                                cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(depths[id].empty());
    }
    size_t observations = 0, depthAgrees = 0;
    for (const auto& [id, point] : model->points) {
        ASSERT_GE(point.track.size(), 2u);
        EXPECT_LT(point.error, 2.0);
        for (const colmap::TrackElement& t : point.track) {
            const colmap::Image& image = model->images.at(t.imageId);
            const ibr::Camera camera = cameraOf(*model, image);
            const auto projected = camera.project(point.position);
            ASSERT_TRUE(projected.has_value());
            const Eigen::Vector2d obs = image.observations.at(t.observationIndex).xy;
            EXPECT_LT((*projected - obs).norm(), 2.0) << "point " << id;
            const cv::Mat& depth = depths[t.imageId];
            const float gtDepth =
                depth.at<float>(static_cast<int>(obs.y()), static_cast<int>(obs.x()));
            const double z = camera.depthOf(point.position);
            if (gtDepth > 0 && std::abs(z - gtDepth) < 0.02 * gtDepth) ++depthAgrees;
            ++observations;
        }
    }
    ASSERT_GT(observations, 0u);
    // Outliers (~1.5 %) and observations at depth edges may disagree; the rest must agree.
    EXPECT_GT(static_cast<double>(depthAgrees) / observations, 0.9);
}

TEST_F(SynthCaptureTest, PointsAreRareOnFoliageGlossyAndSky) {
    auto model = colmap::readModel(s_dir / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    std::array<double, 7> pixelShare{}, obsShare{};
    double pixels = 0, obsCount = 0;
    for (const auto& [id, image] : model->images) {
        const fs::path stem = fs::path(image.name).stem();
        const cv::Mat classes = cv::imread(
            (s_dir / "gt/classes" / (stem.string() + ".png")).string(), cv::IMREAD_UNCHANGED);
        ASSERT_EQ(classes.type(), CV_8UC1);
        for (int y = 0; y < classes.rows; ++y)
            for (int x = 0; x < classes.cols; ++x) {
                const int c = classes.at<uint8_t>(y, x);
                ASSERT_LT(c, 7);
                pixelShare[c] += 1;
                pixels += 1;
            }
        for (const auto& o : image.observations) {
            obsShare[classes.at<uint8_t>(static_cast<int>(o.xy.y()), static_cast<int>(o.xy.x()))] +=
                1;
            obsCount += 1;
        }
    }
    for (int c : {0, 4, 5}) {  // sky, foliage, glossy
        const double p = pixelShare[c] / pixels, o = obsShare[c] / obsCount;
        EXPECT_GT(p, 0.01) << "class " << c << " should be visible in the scene";
        std::printf("class %d: %.4f of pixels, %.4f of observations\n", c, p, o);
        EXPECT_LT(o, 0.25 * p) << "class " << c << ": " << o << " of points vs " << p
                               << " of pixels";
    }
    EXPECT_GT(obsShare[1] + obsShare[2] + obsShare[3], 0.8 * obsCount);
}

TEST_F(SynthCaptureTest, SameSeedSameBytesWhateverTheThreads) {
    const fs::path other = outputDir("capture-1thread");
    auto result = synth::runSynth(smallOptions(other, 1));
    ASSERT_TRUE(result.ok()) << result.error().message;
    const auto files = filesUnder(s_dir);
    ASSERT_EQ(files, filesUnder(other));
    for (const fs::path& f : files) {
        auto a = readFile(s_dir / f);
        auto b = readFile(other / f);
        ASSERT_TRUE(a.ok() && b.ok());
        EXPECT_TRUE(*a == *b) << f << " differs";
    }
}

TEST_F(SynthCaptureTest, RerunWithFewerViewsLeavesNoStaleFiles) {
    const fs::path dir = outputDir("capture-rerun");
    ASSERT_TRUE(synth::runSynth(smallOptions(dir, 0)).ok());
    synth::SynthOptions o = smallOptions(dir, 0);
    o.views = 3;
    o.testViews = 1;
    ASSERT_TRUE(synth::runSynth(o).ok());
    EXPECT_FALSE(fs::exists(dir / "images/view_003.png"));
    EXPECT_FALSE(fs::exists(dir / "gt/images/test_001.png"));
    EXPECT_TRUE(fs::exists(dir / "images/view_002.png"));
}

TEST_F(SynthCaptureTest, ADifferentSeedGivesADifferentCapture) {
    const fs::path other = outputDir("capture-seed2");
    synth::SynthOptions o = smallOptions(other, 0);
    o.seed = 2;
    ASSERT_TRUE(synth::runSynth(o).ok());
    auto a = readFile(s_dir / "sparse/points3D.txt");
    auto b = readFile(other / "sparse/points3D.txt");
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_FALSE(*a == *b);
}
