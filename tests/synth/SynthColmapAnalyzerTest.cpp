// The real COLMAP reads the synthetic model: `colmap model_analyzer` must report the numbers
// of images and points that tessera-bake synth printed into capture.json. Also runs the
// tessera-bake command line end to end. Skipped when /usr/bin/colmap is absent.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <regex>

#include "tessera/core/FileIO.h"

namespace fs = std::filesystem;

namespace {

// The value after "<key>: " in model_analyzer's log output, or -1.
long long analyzerValue(const std::string& log, const std::string& key) {
    const std::regex re("(^|\\s|\\])" + key + ": (\\d+)");
    std::smatch m;
    return std::regex_search(log, m, re) ? std::stoll(m[2].str()) : -1;
}

}  // namespace

TEST(SynthColmap, ModelAnalyzerReportsTheExpectedCounts) {
    if (!fs::exists("/usr/bin/colmap")) GTEST_SKIP() << "colmap is not installed";
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth" / "cli";
    fs::remove_all(dir);
    const std::string synth = fmt::format(
        "\"{}/tessera-bake\" -q synth --out \"{}\" --size 160x112 --views 3 --test-views 1 "
        "--samples 1",
        TESSERA_BIN_DIR, dir.string());
    ASSERT_EQ(std::system(synth.c_str()), 0) << synth;

    auto capture = tessera::readTextFile(dir / "capture.json");
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    const auto json = nlohmann::json::parse(*capture);
    const long long points = json["points"]["count"].get<long long>();
    ASSERT_GT(points, 0);

    const fs::path log = dir / "analyzer.log";
    const std::string analyze = fmt::format(
        "QT_QPA_PLATFORM=offscreen /usr/bin/colmap model_analyzer --path \"{}\" > \"{}\" 2>&1",
        (dir / "sparse").string(), log.string());
    ASSERT_EQ(std::system(analyze.c_str()), 0) << analyze;
    auto text = tessera::readTextFile(log);
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(analyzerValue(*text, "Images"), 3) << *text;
    EXPECT_EQ(analyzerValue(*text, "Registered images"), 3) << *text;
    EXPECT_EQ(analyzerValue(*text, "Points"), points) << *text;
}

TEST(SynthColmap, CommandRejectsABadSize) {
    const std::string cmd = fmt::format(
        "\"{}/tessera-bake\" -q synth --out \"{}\" --size 12by5 2>/dev/null", TESSERA_BIN_DIR,
        (fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth" / "badsize").string());
    EXPECT_NE(std::system(cmd.c_str()), 0);
}
