// The real captures in ../shared/datasets: counts as their SOURCE.md states them and a
// recomputed reprojection error below a pixel; and agreement with the real COLMAP binary
// (model_converter and model_analyzer) when it is installed.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "colmap/ColmapModel.h"
#include "colmap/ModelStats.h"

namespace tessera::colmap {
namespace {
namespace fs = std::filesystem;

struct Dataset {
    const char* name;
    size_t images;
    size_t points;
    size_t observations;
    uint64_t width;
    uint64_t height;
    double meanError;  // SOURCE.md's mean over all observations, pixels
};

// Figures from each dataset's SOURCE.md.
constexpr std::array<Dataset, 4> kDatasets{{
    {"castle30", 30, 23807, 117428, 1536, 1024, 0.35},
    {"herzjesu25", 25, 19551, 113856, 1536, 1024, 0.42},
    {"lundstreet", 29, 7852, 20493, 1008, 756, 0.70},
    {"sceaux", 11, 7842, 37740, 1472, 1085, 0.40},
}};

fs::path datasetDir(const char* name) {
    return fs::path(TESSERA_SHARED_DIR) / "datasets" / name;
}

class RealCapture : public ::testing::TestWithParam<Dataset> {};

TEST_P(RealCapture, CountsAndReprojection) {
    const Dataset& d = GetParam();
    const fs::path sparse = datasetDir(d.name) / "sparse";
    if (!fs::exists(sparse)) GTEST_SKIP() << sparse << " is absent";
    auto read = readModel(sparse);
    ASSERT_TRUE(read.ok()) << read.error().message;
    const Model& model = read.value();
    const ModelStats stats = computeModelStats(model);
    EXPECT_EQ(stats.images, d.images);
    EXPECT_EQ(stats.points, d.points);
    EXPECT_EQ(stats.observations, d.observations);
    EXPECT_EQ(stats.unmatchedKeypoints, 0u);  // SOURCE.md: untriangulated keypoints removed
    ASSERT_EQ(model.cameras.size(), 1u);
    const Camera& camera = model.cameras.begin()->second;
    EXPECT_EQ(camera.model, CameraModel::Pinhole);
    EXPECT_EQ(camera.width, d.width);
    EXPECT_EQ(camera.height, d.height);
    EXPECT_EQ(stats.behindCamera, 0u);
    EXPECT_LT(stats.meanReprojectionError, 1.0);
    EXPECT_NEAR(stats.meanReprojectionError, d.meanError, 0.05);
    EXPECT_LE(stats.minObservationsPerImage, stats.maxObservationsPerImage);
}

INSTANTIATE_TEST_SUITE_P(Datasets, RealCapture, ::testing::ValuesIn(kDatasets),
                         [](const auto& testInfo) { return std::string(testInfo.param.name); });

bool haveColmap() {
    return fs::exists("/usr/bin/colmap");
}

// Runs a colmap subcommand headless; returns its exit status and its combined output.
int runColmap(const std::string& arguments, std::string& output) {
    const std::string command = "QT_QPA_PLATFORM=offscreen colmap " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return -1;
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    return pclose(pipe);
}

// COLMAP normalizes quaternions when it reads, and parses text through long double, which
// rounds some decimals to the neighbouring double (we parse correctly rounded): doubles
// compare to within an ulp or two, everything else must be identical.
template <class A, class B>
bool near(const A& a, const B& b) {
    return ((a - b).array().abs() <= 1e-15 * (1 + a.array().abs())).all();
}
bool near(double a, double b) {
    return std::abs(a - b) <= 1e-15 * (1 + std::abs(a));
}

void expectSameModel(const Model& a, const Model& b) {
    ASSERT_EQ(a.cameras.size(), b.cameras.size());
    ASSERT_EQ(a.images.size(), b.images.size());
    ASSERT_EQ(a.points.size(), b.points.size());
    for (const auto& [id, camera] : a.cameras) {
        const Camera& other = b.cameras.at(id);
        EXPECT_EQ(camera.model, other.model);
        EXPECT_EQ(camera.width, other.width);
        EXPECT_EQ(camera.height, other.height);
        ASSERT_EQ(camera.params.size(), other.params.size());
        for (size_t i = 0; i < camera.params.size(); ++i)
            EXPECT_TRUE(near(camera.params[i], other.params[i]));
    }
    for (const auto& [id, image] : a.images) {
        const Image& other = b.images.at(id);
        EXPECT_LT((image.rotation.coeffs() - other.rotation.coeffs()).norm(), 1e-12);
        EXPECT_TRUE(near(image.translation, other.translation));
        EXPECT_EQ(image.cameraId, other.cameraId);
        EXPECT_EQ(image.name, other.name);
        ASSERT_EQ(image.observations.size(), other.observations.size());
        for (size_t i = 0; i < image.observations.size(); ++i) {
            EXPECT_TRUE(near(image.observations[i].xy, other.observations[i].xy));
            EXPECT_EQ(image.observations[i].point3DId, other.observations[i].point3DId);
        }
    }
    for (const auto& [id, point] : a.points) {
        const Point3D& other = b.points.at(id);
        EXPECT_TRUE(near(point.position, other.position));
        EXPECT_EQ(point.colour, other.colour);
        EXPECT_TRUE(near(point.error, other.error));
        ASSERT_EQ(point.track.size(), other.track.size());
        for (size_t i = 0; i < point.track.size(); ++i) {
            EXPECT_EQ(point.track[i].imageId, other.track[i].imageId);
            EXPECT_EQ(point.track[i].observationIndex, other.track[i].observationIndex);
        }
    }
}

TEST(RealColmap, ModelConverterBinaryMatchesOurTextReader) {
    if (!haveColmap()) GTEST_SKIP() << "colmap is not installed";
    const fs::path sparse = datasetDir("lundstreet") / "sparse";
    if (!fs::exists(sparse)) GTEST_SKIP() << sparse << " is absent";
    const fs::path out = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / "converted";
    fs::remove_all(out);
    fs::create_directories(out);
    std::string log;
    ASSERT_EQ(runColmap("model_converter --input_path " + sparse.string() + " --output_path " +
                            out.string() + " --output_type BIN",
                        log),
              0)
        << log;
    auto fromText = readTextModel(sparse);
    auto fromBinary = readBinaryModel(out);
    ASSERT_TRUE(fromText.ok()) << fromText.error().message;
    ASSERT_TRUE(fromBinary.ok()) << fromBinary.error().message;
    expectSameModel(fromText.value(), fromBinary.value());
}

TEST(RealColmap, ModelAnalyzerAcceptsOurWriter) {
    if (!haveColmap()) GTEST_SKIP() << "colmap is not installed";
    const fs::path sparse = datasetDir("lundstreet") / "sparse";
    if (!fs::exists(sparse)) GTEST_SKIP() << sparse << " is absent";
    auto model = readModel(sparse);
    ASSERT_TRUE(model.ok()) << model.error().message;
    for (ModelFormat format : {ModelFormat::Text, ModelFormat::Binary}) {
        const fs::path out = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" /
                             (format == ModelFormat::Text ? "ours_text" : "ours_bin");
        fs::remove_all(out);
        ASSERT_TRUE(writeModel(model.value(), out, format).ok());
        std::string log;
        ASSERT_EQ(runColmap("model_analyzer --path " + out.string(), log), 0) << log;
        EXPECT_NE(log.find("Images: 29"), std::string::npos) << log;
        EXPECT_NE(log.find("Points: 7852"), std::string::npos) << log;
        EXPECT_NE(log.find("Observations: 20493"), std::string::npos) << log;
    }
}

}  // namespace
}  // namespace tessera::colmap
