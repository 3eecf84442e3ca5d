// `tessera-bake capture` end to end with the real COLMAP on 6 downscaled photos of a real
// capture: every photo must register and the model must reproject within 2 px. Skipped
// (with a message) where COLMAP or ../shared/datasets is absent. Also its error paths.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <filesystem>

#include "colmap/ColmapModel.h"
#include "colmap/ModelStats.h"
#include "capture/CaptureRun.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "capture" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST(Capture, RegistersSixDownscaledPhotosOfARealCapture) {
    if (!fs::exists("/usr/bin/colmap")) GTEST_SKIP() << "colmap is not installed (scripts/setup)";
    const fs::path source = fs::path(TESSERA_SHARED_DIR) / "datasets" / "herzjesu25" / "images";
    if (!fs::is_directory(source)) GTEST_SKIP() << source << " is absent";
    const fs::path dir = scratch("herzjesu6");
    fs::create_directories(dir / "photos");
    for (int i = 0; i < 6; ++i) {
        const std::string name = fmt::format("{:04d}.jpg", i);
        fs::create_symlink(source / name, dir / "photos" / name);
    }
    const std::string cmd = fmt::format(
        "\"{}/tessera-bake\" -q capture \"{}\" --out \"{}\" --max-size 400 --max-features 1024 "
        "--threads 2",
        TESSERA_BIN_DIR, (dir / "photos").string(), (dir / "capture").string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    auto model = tessera::colmap::readModel(dir / "capture" / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    EXPECT_EQ(model->images.size(), 6u);
    const auto stats = tessera::colmap::computeModelStats(*model);
    EXPECT_GT(stats.points, 300u);
    EXPECT_LT(stats.meanReprojectionError, 2.0);
    EXPECT_EQ(stats.behindCamera, 0u);
    EXPECT_TRUE(fs::exists(dir / "capture" / "colmap" / "colmap.log"));
    for (const auto& [id, image] : model->images)
        EXPECT_TRUE(fs::exists(dir / "capture" / "images" / image.name)) << image.name;
}

TEST(Capture, RejectsTooFewPhotos) {
    const fs::path dir = scratch("few");
    fs::create_directories(dir / "photos");
    tessera::capture::CaptureOptions o;
    o.photos = dir / "photos";
    o.out = dir / "capture";
    auto r = tessera::capture::runCapture(o);
    ASSERT_FALSE(r.ok());
    if (fs::exists("/usr/bin/colmap")) {
        EXPECT_NE(r.error().message.find("too few images: 0"), std::string::npos) << r.error().message;
    }
}

TEST(Capture, SaysHowToInstallColmapWhenItIsMissing) {
    const fs::path dir = scratch("nocolmap");
    const std::string cmd = fmt::format(
        "PATH=/nonexistent \"{}/tessera-bake\" capture \"{}\" --out \"{}\" > \"{}\" 2>&1",
        TESSERA_BIN_DIR, dir.string(), (dir / "capture").string(), (dir / "log.txt").string());
    EXPECT_NE(std::system(cmd.c_str()), 0);
    std::ifstream in(dir / "log.txt");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("COLMAP is not installed"), std::string::npos) << text;
    EXPECT_NE(text.find("apt-get install colmap"), std::string::npos) << text;
}
