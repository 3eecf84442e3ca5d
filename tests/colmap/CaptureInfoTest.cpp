// inspectCapture on a small capture folder built here, and its errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "colmap/CaptureInfo.h"
#include "colmap/ColmapTestModels.h"
#include "tessera/core/FileIO.h"

namespace tessera::colmap {
namespace {
namespace fs = std::filesystem;

fs::path makeCapture(const std::string& name, bool withGt) {
    const fs::path root = fs::path(TESSERA_TEST_OUTPUT_DIR) / "colmap" / name;
    fs::remove_all(root);
    const Model model = testing::makeSmallModel();
    EXPECT_TRUE(writeBinaryModel(model, root / "sparse" / "0").ok());
    // Two of the three registered images have a file, plus one unregistered file.
    for (const char* file : {"dir/img_1.png", "dir/img_2.png", "extra.png"}) {
        fs::create_directories((root / "images" / file).parent_path());
        EXPECT_TRUE(writeTextFileAtomic(root / "images" / file, "x").ok());
    }
    if (withGt) {
        Model gt = model;
        gt.images.erase(30);
        EXPECT_TRUE(writeTextModel(gt, root / "gt" / "sparse").ok());
        fs::create_directories(root / "gt" / "images");
        fs::create_directories(root / "gt" / "depth");
        for (int i = 0; i < 2; ++i)
            EXPECT_TRUE(
                writeTextFileAtomic(root / "gt" / "images" / fmt::format("{}.png", i), "x").ok());
        for (int i = 0; i < 3; ++i)
            EXPECT_TRUE(
                writeTextFileAtomic(root / "gt" / "depth" / fmt::format("{}.exr", i), "x").ok());
    }
    return root;
}

TEST(CaptureInfo, CountsEverything) {
    const fs::path root = makeCapture("capture_gt", true);
    auto info = inspectCapture(root);
    ASSERT_TRUE(info.ok()) << info.error().message;
    EXPECT_EQ(info->format, ModelFormat::Binary);
    EXPECT_EQ(info->modelDir, root / "sparse" / "0");
    EXPECT_EQ(info->imageFiles, 3u);
    EXPECT_EQ(info->stats.images, 3u);
    EXPECT_EQ(info->registeredWithoutFile, 1u);
    EXPECT_EQ(info->stats.points, 4u);
    EXPECT_EQ(info->stats.observations, 8u);
    EXPECT_EQ(info->stats.unmatchedKeypoints, 8u);
    EXPECT_DOUBLE_EQ(info->stats.meanTrackLength, 2.0);
    EXPECT_EQ(info->stats.minObservationsPerImage, 0u);
    EXPECT_EQ(info->stats.maxObservationsPerImage, 4u);
    EXPECT_TRUE(info->groundTruth.present);
    EXPECT_TRUE(info->groundTruth.hasModel);
    EXPECT_EQ(info->groundTruth.testCameras, 2u);
    EXPECT_EQ(info->groundTruth.imageFiles, 2u);
    EXPECT_EQ(info->groundTruth.depthMaps, 3u);
    const nlohmann::json json = captureInfoJson(info.value());
    EXPECT_EQ(json["gt"]["depthMaps"], 3);
    EXPECT_EQ(json["images"]["registered"], 3);
    EXPECT_NE(captureInfoText(info.value()).find("2 test cameras"), std::string::npos);
}

TEST(CaptureInfo, WithoutGroundTruth) {
    auto info = inspectCapture(makeCapture("capture_nogt", false));
    ASSERT_TRUE(info.ok()) << info.error().message;
    EXPECT_FALSE(info->groundTruth.present);
    EXPECT_NE(captureInfoText(info.value()).find("gt: absent"), std::string::npos);
}

TEST(CaptureInfo, ErrorsNameTheFileAtFault) {
    const fs::path root = makeCapture("capture_bad", false);
    fs::remove_all(root / "images");
    auto missing = inspectCapture(root);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find((root / "images").string()), std::string::npos);

    const fs::path broken = makeCapture("capture_broken", false);
    ASSERT_TRUE(writeTextFileAtomic(broken / "sparse" / "0" / "points3D.bin", "short").ok());
    auto bad = inspectCapture(broken);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find((broken / "sparse" / "0" / "points3D.bin").string()),
              std::string::npos)
        << bad.error().message;
}

}  // namespace
}  // namespace tessera::colmap
