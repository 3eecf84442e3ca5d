// Text and binary round trips, determinism, folder resolution.
#include <gtest/gtest.h>

#include <filesystem>

#include "colmap/ColmapTestModels.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace {
namespace fs = std::filesystem;

fs::path outDir(const std::string& name) {
    fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / name;
    fs::remove_all(dir);
    return dir;
}

std::vector<std::byte> bytesOf(const fs::path& file) {
    auto bytes = readFile(file);
    EXPECT_TRUE(bytes.ok()) << bytes.error().message;
    return bytes.ok() ? bytes.value() : std::vector<std::byte>{};
}

class RoundTrip : public ::testing::TestWithParam<ModelFormat> {};

TEST_P(RoundTrip, WriteReadEqualAndBytesStable) {
    const ModelFormat format = GetParam();
    const std::string ext = format == ModelFormat::Text ? ".txt" : ".bin";
    const Model model = testing::makeSmallModel();
    const fs::path a = outDir(format == ModelFormat::Text ? "rt_text_a" : "rt_bin_a");
    const fs::path b = outDir(format == ModelFormat::Text ? "rt_text_b" : "rt_bin_b");
    ASSERT_TRUE(writeModel(model, a, format).ok());
    auto read = readModel(a);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_TRUE(testing::sameModel(model, read.value()));
    // Writing what was read gives the same bytes (deterministic, exact doubles).
    ASSERT_TRUE(writeModel(read.value(), b, format).ok());
    for (const char* stem : {"cameras", "images", "points3D"}) {
        const std::string name = std::string(stem) + ext;
        EXPECT_EQ(bytesOf(a / name), bytesOf(b / name)) << name;
    }
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(ModelFormat::Text, ModelFormat::Binary));

TEST(ColmapModel, TextAndBinaryAgree) {
    const Model model = testing::makeSmallModel();
    const fs::path text = outDir("agree_text");
    const fs::path binary = outDir("agree_bin");
    ASSERT_TRUE(writeTextModel(model, text).ok());
    ASSERT_TRUE(writeBinaryModel(model, binary).ok());
    auto fromText = readTextModel(text);
    auto fromBinary = readBinaryModel(binary);
    ASSERT_TRUE(fromText.ok() && fromBinary.ok());
    EXPECT_TRUE(testing::sameModel(fromText.value(), fromBinary.value()));
}

TEST(ColmapModel, ReadsSubfolderZero) {
    const fs::path dir = outDir("sub");
    ASSERT_TRUE(writeBinaryModel(testing::makeSmallModel(), dir / "0").ok());
    fs::path resolved;
    auto format = detectModel(dir, resolved);
    ASSERT_TRUE(format.ok());
    EXPECT_EQ(format.value(), ModelFormat::Binary);
    EXPECT_EQ(resolved, dir / "0");
    EXPECT_TRUE(readModel(dir).ok());
}

TEST(ColmapModel, MissingModelNamesFolder) {
    const fs::path dir = outDir("missing");
    fs::create_directories(dir);
    auto model = readModel(dir);
    ASSERT_FALSE(model.ok());
    EXPECT_NE(model.error().message.find(dir.string()), std::string::npos);
}

TEST(ColmapModel, IncompleteModelNamesMissingFile) {
    const fs::path dir = outDir("incomplete");
    ASSERT_TRUE(writeTextModel(testing::makeSmallModel(), dir).ok());
    fs::remove(dir / "points3D.txt");
    auto model = readModel(dir);
    ASSERT_FALSE(model.ok());
    EXPECT_EQ(model.error().message.find((dir / "points3D.txt").string() + ": missing"), 0u)
        << model.error().message;
}

TEST(ColmapModel, WriterRejectsBadReferencesAndNames) {
    Model model = testing::makeSmallModel();
    model.images[10].cameraId = 99;
    EXPECT_FALSE(writeModel(model, outDir("bad_ref"), ModelFormat::Text).ok());
    model = testing::makeSmallModel();
    model.images[10].name = "with space.png";
    auto status = writeTextModel(model, outDir("bad_name"));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("white space"), std::string::npos);
}

TEST(ColmapModel, CameraModelTable) {
    EXPECT_EQ(cameraModelParamCount(CameraModel::SimplePinhole), 3);
    EXPECT_EQ(cameraModelParamCount(CameraModel::FullOpenCV), 12);
    EXPECT_EQ(cameraModelParamCount(CameraModel::ThinPrismFisheye), 12);
    for (int id = 0; id <= 10; ++id) {
        auto model = cameraModelFromId(id);
        ASSERT_TRUE(model.ok());
        auto byName = cameraModelFromName(cameraModelName(model.value()));
        ASSERT_TRUE(byName.ok());
        EXPECT_EQ(byName.value(), model.value());
    }
    EXPECT_FALSE(cameraModelFromId(11).ok());
    EXPECT_FALSE(cameraModelFromId(-1).ok());
    EXPECT_FALSE(cameraModelFromName("pinhole").ok());
}

}  // namespace
}  // namespace tessera::colmap
