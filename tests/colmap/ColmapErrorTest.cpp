// A hand-written text model checked field by field, malformed text naming file and line,
// and every truncation of a binary model failing cleanly.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "colmap/ColmapTestModels.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace {
namespace fs = std::filesystem;

const char* kCameras =
    "# Camera list\n"
    "1 SIMPLE_RADIAL 100 80 90.5 50 40 -0.01\n"
    "\n"
    "2 PINHOLE 64 48 60 61 32 24\n";
const char* kImages =
    "# Image list\n"
    "7 1 0 0 0 0.5 -1 2 2 a.jpg\n"
    "10 20 2 30.5 -1 -1 40 5.5 5\r\n"
    "3 0.7071067811865476 0.7071067811865476 0 0 1 2 3 1 sub/b.jpg\n"
    "\n";
const char* kPoints =
    "# 3D point list\n"
    "5 1.5 2.5 -3 10 20 30 0.25 7 2\n"
    "2 0 0 1 255 0 0 0 7 0\n";

fs::path writeText(const std::string& name, const char* cameras, const char* images,
                   const char* points) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    EXPECT_TRUE(writeTextFileAtomic(dir / "cameras.txt", cameras).ok());
    EXPECT_TRUE(writeTextFileAtomic(dir / "images.txt", images).ok());
    EXPECT_TRUE(writeTextFileAtomic(dir / "points3D.txt", points).ok());
    return dir;
}

TEST(ColmapText, HandWrittenModelFieldByField) {
    auto read = readModel(writeText("hand", kCameras, kImages, kPoints));
    ASSERT_TRUE(read.ok()) << read.error().message;
    const Model& model = read.value();
    ASSERT_EQ(model.cameras.size(), 2u);
    const Camera& c1 = model.cameras.at(1);
    EXPECT_EQ(c1.model, CameraModel::SimpleRadial);
    EXPECT_EQ(c1.width, 100u);
    EXPECT_EQ(c1.height, 80u);
    EXPECT_EQ(c1.params, (std::vector<double>{90.5, 50, 40, -0.01}));
    EXPECT_EQ(model.cameras.at(2).model, CameraModel::Pinhole);

    ASSERT_EQ(model.images.size(), 2u);
    const Image& i7 = model.images.at(7);
    EXPECT_EQ(i7.rotation.w(), 1.0);
    EXPECT_EQ(i7.translation, Eigen::Vector3d(0.5, -1, 2));
    EXPECT_EQ(i7.cameraId, 2u);
    EXPECT_EQ(i7.name, "a.jpg");
    ASSERT_EQ(i7.observations.size(), 3u);
    EXPECT_EQ(i7.observations[0].xy, Eigen::Vector2d(10, 20));
    EXPECT_EQ(i7.observations[0].point3DId, 2u);
    EXPECT_EQ(i7.observations[1].xy, Eigen::Vector2d(30.5, -1));
    EXPECT_EQ(i7.observations[1].point3DId, kInvalidPoint3D);
    EXPECT_EQ(i7.observations[2].point3DId, 5u);
    const Image& i3 = model.images.at(3);
    EXPECT_EQ(i3.name, "sub/b.jpg");
    EXPECT_EQ(i3.rotation.x(), 0.7071067811865476);
    EXPECT_TRUE(i3.observations.empty());

    ASSERT_EQ(model.points.size(), 2u);
    const Point3D& p5 = model.points.at(5);
    EXPECT_EQ(p5.position, Eigen::Vector3d(1.5, 2.5, -3));
    EXPECT_EQ(p5.colour, (std::array<uint8_t, 3>{10, 20, 30}));
    EXPECT_EQ(p5.error, 0.25);
    ASSERT_EQ(p5.track.size(), 1u);
    EXPECT_EQ(p5.track[0].imageId, 7u);
    EXPECT_EQ(p5.track[0].observationIndex, 2u);
}

// parseTextModel is what readTextModel runs on the files' contents (the fuzz target's
// entry point): the same model, and errors naming the same files.
TEST(ColmapText, InMemoryParseMatchesTheFiles) {
    auto files = readTextModel(writeText("in-memory", kCameras, kImages, kPoints));
    auto memory = parseTextModel(kCameras, kImages, kPoints, "mem");
    ASSERT_TRUE(files.ok()) << files.error().message;
    ASSERT_TRUE(memory.ok()) << memory.error().message;
    EXPECT_EQ(memory->cameras.size(), files->cameras.size());
    EXPECT_EQ(memory->images.at(7).name, files->images.at(7).name);
    EXPECT_EQ(memory->points.at(5).track.size(), files->points.at(5).track.size());
    auto bad = parseTextModel(kCameras, "1 2 3\n", kPoints, "mem");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("images.txt:1"), std::string::npos) << bad.error().message;
}

struct BadCase {
    const char* name;
    const char* cameras;
    const char* images;
    const char* points;
    const char* file;   // file the error must name
    const char* where;  // ":line" or "" for cross-reference errors
    const char* what;   // part of the message
};

class MalformedText : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedText, NamesFileLineAndProblem) {
    const BadCase& c = GetParam();
    const fs::path dir = writeText(std::string("bad_") + c.name, c.cameras, c.images, c.points);
    auto read = readModel(dir);
    ASSERT_FALSE(read.ok());
    const std::string& message = read.error().message;
    EXPECT_NE(message.find((dir / c.file).string() + c.where), std::string::npos) << message;
    EXPECT_NE(message.find(c.what), std::string::npos) << message;
    RecordProperty("message", message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedText,
    ::testing::Values(BadCase{"fields", "1 PINHOLE 64 48\n", kImages, kPoints, "cameras.txt",
                              ":1:", "takes 4 parameters"},
                      BadCase{"model", "# c\n1 PINHOL 64 48 1 2 3 4\n", kImages, kPoints,
                              "cameras.txt", ":2:", "unknown camera model"},
                      BadCase{"number", "1 PINHOLE 64 48 1 2 x3 4\n2 PINHOLE 1 1 1 1 1 1\n",
                              kImages, kPoints, "cameras.txt", ":1:", "not a number"},
                      BadCase{"dupcam", "1 PINHOLE 64 48 1 2 3 4\n1 PINHOLE 64 48 1 2 3 4\n",
                              kImages, kPoints, "cameras.txt", ":2:", "duplicate CAMERA_ID"},
                      BadCase{"imgfields", kCameras, "7 1 0 0 0 0.5 -1 2 2\n\n", kPoints,
                              "images.txt", ":1:", "got 9 fields"},
                      BadCase{"triples", kCameras, "7 1 0 0 0 0.5 -1 2 2 a.jpg\n1 2\n", kPoints,
                              "images.txt", ":2:", "triples"},
                      BadCase{"pointid", kCameras, "7 1 0 0 0 0.5 -1 2 2 a.jpg\n1 2 -2\n", kPoints,
                              "images.txt", ":2:", "POINT3D_ID"},
                      BadCase{"dupimg", kCameras,
                              "7 1 0 0 0 0 0 0 1 a.jpg\n\n7 1 0 0 0 0 0 0 1 b.jpg\n\n", "",
                              "images.txt", ":3:", "duplicate IMAGE_ID"},
                      BadCase{"colour", kCameras, kImages, "5 1 2 3 256 0 0 0.1\n", "points3D.txt",
                              ":1:", "out of range"},
                      BadCase{"pairs", kCameras, kImages, "5 1 2 3 1 0 0 0.1 7\n", "points3D.txt",
                              ":1:", "pairs"},
                      BadCase{"nan", kCameras, kImages, "5 1 nan 3 1 0 0 0.1\n", "points3D.txt",
                              ":1:", "not finite"},
                      BadCase{"unknowncam", kCameras, "7 1 0 0 0 0 0 0 9 a.jpg\n\n", "",
                              "images.txt", "", "unknown camera 9"},
                      BadCase{"unknownpoint", kCameras, kImages, "5 1.5 2.5 -3 10 20 30 0.25 7 2\n",
                              "images.txt", "", "unknown point 2"},
                      BadCase{"unknownimage", kCameras, kImages,
                              "5 1 2 3 1 0 0 0.1 7 2 8 0\n2 0 0 1 255 0 0 0 7 0\n", "points3D.txt",
                              "", "unknown image 8"},
                      BadCase{"index", kCameras, kImages,
                              "5 1.5 2.5 -3 10 20 30 0.25 7 3\n2 0 0 1 255 0 0 0 7 0\n",
                              "points3D.txt", "", "observation 3 of image 7"}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(ColmapBinary, EveryTruncationFailsCleanly) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / "trunc";
    fs::remove_all(dir);
    ASSERT_TRUE(writeBinaryModel(testing::makeSmallModel(), dir).ok());
    const char* names[3] = {"cameras.bin", "images.bin", "points3D.bin"};
    std::vector<std::byte> files[3];
    for (int f = 0; f < 3; ++f) {
        auto bytes = readFile(dir / names[f]);
        ASSERT_TRUE(bytes.ok());
        files[f] = bytes.value();
    }
    ASSERT_TRUE(parseBinaryModel(files[0], files[1], files[2], dir).ok());
    for (int f = 0; f < 3; ++f) {
        for (size_t length = 0; length < files[f].size(); ++length) {
            std::span<const std::byte> parts[3] = {files[0], files[1], files[2]};
            parts[f] = parts[f].first(length);
            auto read = parseBinaryModel(parts[0], parts[1], parts[2], dir);
            ASSERT_FALSE(read.ok()) << names[f] << " cut to " << length;
            const std::string& message = read.error().message;
            // Either the cut file reports a byte offset, or (a cut exactly between records)
            // a later cross-reference check fails.
            const bool namesOffset = message.find((dir / names[f]).string() + ": byte ") == 0;
            EXPECT_TRUE(namesOffset || message.find("unknown") != std::string::npos ||
                        message.find("which has") != std::string::npos ||
                        message.find("does not observe") != std::string::npos)
                << message;
        }
    }
}

TEST(ColmapBinary, HugeCountRejectedBeforeAllocating) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / "huge";
    fs::remove_all(dir);
    ASSERT_TRUE(writeBinaryModel(testing::makeSmallModel(), dir).ok());
    auto bytes = readFile(dir / "points3D.bin");
    ASSERT_TRUE(bytes.ok());
    std::vector<std::byte> corrupt = bytes.value();
    const uint64_t huge = uint64_t(1) << 60;
    std::memcpy(corrupt.data(), &huge, sizeof huge);
    ASSERT_TRUE(writeFileAtomic(dir / "points3D.bin", corrupt).ok());
    auto read = readBinaryModel(dir);
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("points3D.bin: byte 0: point count"), std::string::npos)
        << read.error().message;
}

TEST(ColmapBinary, UnknownModelIdNamesOffset) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / "modelid";
    fs::remove_all(dir);
    ASSERT_TRUE(writeBinaryModel(testing::makeSmallModel(), dir).ok());
    auto bytes = readFile(dir / "cameras.bin");
    ASSERT_TRUE(bytes.ok());
    std::vector<std::byte> corrupt = bytes.value();
    const int32_t bad = 42;
    std::memcpy(corrupt.data() + 12, &bad, sizeof bad);
    ASSERT_TRUE(writeFileAtomic(dir / "cameras.bin", corrupt).ok());
    auto read = readBinaryModel(dir);
    ASSERT_FALSE(read.ok());
    EXPECT_NE(read.error().message.find("cameras.bin: byte 12: unknown camera model id 42"),
              std::string::npos)
        << read.error().message;
}

}  // namespace
}  // namespace tessera::colmap
