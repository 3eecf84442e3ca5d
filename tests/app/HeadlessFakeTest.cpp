// Headless rendering through the whole program over the stand-in renderer (fake-view): the
// numbered frames of the default path, --camera-of of an input and a held-out view, an
// unknown name, and --video. Needs a Vulkan device (lavapipe); skips without one.
#include <nlohmann/json.hpp>

#include <fstream>

#include "ViewerTestUtil.h"
#include "vulkan/VulkanFixture.h"

namespace tessera::app::test {
namespace {

class HeadlessFake : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string reason = vk::test::vulkanUnavailableReason();
        if (!reason.empty()) GTEST_SKIP() << "no Vulkan here: " << reason;
        m_dir = scratchDir(fmt::format("headless-{}", ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    }
    RunResult run(std::vector<std::string> args) const {
        args.insert(args.begin(), fixturePackage().string());
        return runCommand(commandLine(fs::path(TESSERA_BIN_DIR) / "fake-view", args));
    }
    fs::path m_dir;
};

TEST_F(HeadlessFake, DefaultPathWritesNumberedFrames) {
    const fs::path out = m_dir / "frames";
    // Three views 2 s apart: a 4 s path, 9 frames at 2 fps.
    const RunResult r = run({"--headless", "--out", out.string(), "--size", "40x30", "--fps", "2", "--mode", "plan"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (int i = 0; i < 9; ++i) {
        const Png png = readPng(out / fmt::format("frame_{:04d}.png", i));
        ASSERT_EQ(png.width, 40) << i;
        ASSERT_EQ(png.height, 30) << i;
    }
    EXPECT_FALSE(fs::exists(out / "frame_0009.png"));
    // The fake colours red by the camera's x: the walkthrough moves from view_0 to view_2.
    EXPECT_LT(readPng(out / "frame_0000.png").at(0, 0)[0], readPng(out / "frame_0008.png").at(0, 0)[0]);
}

// Paths that would render without end, none at all, or garbage are refused before any frame
// (and before the output folder is made): the file is named, the exit status is 1.
TEST_F(HeadlessFake, AbsurdPathsAreRefused) {
    auto pathFile = [&](const std::string& name, double endTime, double x) {
        const fs::path file = m_dir / name;
        std::ofstream(file) << fmt::format(R"({{"version": 1, "keyframes": [
            {{"time": 0, "position": [0, 0, 0], "orientation": [1, 0, 0, 0], "fov_y": 60}},
            {{"time": {}, "position": [{}, 0, 0], "orientation": [1, 0, 0, 0], "fov_y": 40}}]}})",
                                           endTime, x);
        return file;
    };
    for (double duration : {1e5, 1e9}) {
        const fs::path file = pathFile(fmt::format("long{:g}.json", duration), duration, 1);
        const fs::path out = m_dir / fmt::format("long{:g}", duration);
        const RunResult r = run({"--headless", "--out", out.string(), "--size", "8x6", "--path", file.string()});
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("--max-frames"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(out));
    }
    // --max-frames raises the limit: 2 s at 2 fps is 5 frames.
    const fs::path shortPath = pathFile("short.json", 2, 1);
    const RunResult limited = run({"--headless", "--out", (m_dir / "lim").string(), "--size", "8x6", "--fps", "2",
                                   "--max-frames", "4", "--path", shortPath.string()});
    EXPECT_EQ(limited.exitCode, 1) << limited.output;
    const RunResult raised = run({"--headless", "--out", (m_dir / "ok").string(), "--size", "8x6", "--fps", "2",
                                  "--max-frames", "5", "--path", shortPath.string()});
    EXPECT_EQ(raised.exitCode, 0) << raised.output;
    EXPECT_TRUE(fs::exists(m_dir / "ok" / "frame_0004.png"));

    const fs::path far = pathFile("far.json", 1, 1e300);
    const RunResult garbage = run({"--headless", "--out", (m_dir / "far").string(), "--size", "8x6", "--path", far.string()});
    EXPECT_EQ(garbage.exitCode, 1) << garbage.output;
    EXPECT_NE(garbage.output.find(far.string()), std::string::npos) << garbage.output;
    EXPECT_NE(garbage.output.find("absurd"), std::string::npos) << garbage.output;
    EXPECT_FALSE(fs::exists(m_dir / "far"));
}

// Output paths are checked before the package is opened or a device is made.
TEST_F(HeadlessFake, BadOutputPathsFailFirst) {
    const RunResult video = run({"--headless", "--out", (m_dir / "v").string(), "--video", m_dir.string()});
    EXPECT_EQ(video.exitCode, 1) << video.output;
    EXPECT_NE(video.output.find("--video"), std::string::npos) << video.output;
    const RunResult device = run({"--headless", "--out", "/dev/full"});
    EXPECT_EQ(device.exitCode, 1) << device.output;
    EXPECT_NE(device.output.find("/dev/full"), std::string::npos) << device.output;
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
    const RunResult json = run({"--bench", "--json", (m_dir / "missing" / "b.json").string()});
    EXPECT_EQ(json.exitCode, 1) << json.output;
    EXPECT_NE(json.output.find("does not exist"), std::string::npos) << json.output;
    EXPECT_FALSE(fs::exists(m_dir / "v"));
}

TEST_F(HeadlessFake, FreePathAndAPathFile) {
    const RunResult free = run({"--headless", "--out", (m_dir / "free").string(), "--size", "16x12", "--fps", "1", "--path", "free"});
    ASSERT_EQ(free.exitCode, 0) << free.output;
    EXPECT_TRUE(fs::exists(m_dir / "free" / "frame_0004.png"));
    const fs::path path = m_dir / "path.json";
    std::ofstream(path) << R"({"version": 1, "keyframes": [
        {"time": 0, "position": [0, 0, 0], "orientation": [1, 0, 0, 0], "fov_y": 60},
        {"time": 1, "position": [2, 0, 0], "orientation": [1, 0, 0, 0], "fov_y": 40}]})";
    const RunResult file = run({"--headless", "--out", (m_dir / "file").string(), "--size", "16x12", "--fps", "4", "--path", path.string()});
    ASSERT_EQ(file.exitCode, 0) << file.output;
    EXPECT_TRUE(fs::exists(m_dir / "file" / "frame_0004.png"));
    EXPECT_FALSE(fs::exists(m_dir / "file" / "frame_0005.png"));
}

TEST_F(HeadlessFake, CameraOfRendersOneFrameAtTheViewsSize) {
    const RunResult input = run({"--headless", "--out", (m_dir / "input").string(), "--camera-of", "view_1"});
    ASSERT_EQ(input.exitCode, 0) << input.output;
    const Png a = readPng(m_dir / "input" / "frame_0000.png");
    EXPECT_EQ(a.width, 160);
    EXPECT_EQ(a.height, 120);
    EXPECT_EQ(a.at(0, 0)[0], 100);  // camera x = 1
    EXPECT_FALSE(fs::exists(m_dir / "input" / "frame_0001.png"));
    const RunResult held = run({"--headless", "--out", (m_dir / "held").string(), "--camera-of", "held_out"});
    ASSERT_EQ(held.exitCode, 0) << held.output;
    EXPECT_EQ(readPng(m_dir / "held" / "frame_0000.png").width, 80);
    const RunResult sized = run({"--headless", "--out", (m_dir / "sized").string(), "--camera-of", "held_out", "--size", "20x15"});
    ASSERT_EQ(sized.exitCode, 0) << sized.output;
    EXPECT_EQ(readPng(m_dir / "sized" / "frame_0000.png").height, 15);
}

TEST_F(HeadlessFake, UnknownCameraOfNameListsTheNames) {
    const RunResult r = run({"--headless", "--out", m_dir.string(), "--camera-of", "nobody"});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    // After the device line the Vulkan layer logs: one error line naming the package.
    EXPECT_NE(r.output.find(fmt::format("error: {}: --camera-of: no input or held-out view named 'nobody'", fixturePackage().string())),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("view_0, view_1, view_2, held_out (held out)"), std::string::npos) << r.output;
}

TEST_F(HeadlessFake, BenchReportsEveryMode) {
    const RunResult r = run({"--bench", "--bench-frames", "5", "--size", "64x48", "--validation"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* mode : {"\nselective ", "\nfplan ", "\nplan ", "\nswarp "})
        EXPECT_NE(r.output.find(mode), std::string::npos) << mode << r.output;
    EXPECT_NE(r.output.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.output;
}

TEST_F(HeadlessFake, BenchWritesJsonAndPlot) {
    const fs::path json = m_dir / "bench.json";
    const RunResult r = run({"--bench", "--frames", "3", "--size", "64x48", "--json", json.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* key : {"median_ms", "p90_ms", "speedup_vs_swarp", "device", "size", "frames"})
        EXPECT_TRUE(j.contains(key)) << key << "\n" << j.dump(2);
    EXPECT_EQ(j["frames"], 3);
    EXPECT_EQ(j["size"], nlohmann::json({64, 48}));
    for (const char* mode : {"selective", "fplan", "plan", "swarp"}) {
        EXPECT_GT(j["median_ms"][mode].get<double>(), 0) << mode;
        EXPECT_GE(j["p90_ms"][mode].get<double>(), j["median_ms"][mode].get<double>()) << mode;
    }
    EXPECT_NE(r.output.find("selective/swarp"), std::string::npos) << r.output;
    // The box plot goes beside the JSON unless --plot says where.
    EXPECT_GT(readPng(m_dir / "bench.png").width, 0) << r.output;
    const RunResult plot = run({"--bench", "--frames", "3", "--size", "32x24", "--plot", (m_dir / "box.png").string()});
    ASSERT_EQ(plot.exitCode, 0) << plot.output;
    EXPECT_GT(readPng(m_dir / "box.png").width, 0) << plot.output;
}

TEST_F(HeadlessFake, EvalNamesTheMissingPhoto) {
    // The fake's held-out camera records held_out.png, which is not beside the fixture: the
    // one line names the view and where it was looked for.
    const RunResult r = run({"--eval"});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("the photo of held-out view 'held_out' is not found (looked at "), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("held_out.png); give its folder with --photos DIR"), std::string::npos) << r.output;
}

TEST_F(HeadlessFake, VideoThroughFfmpeg) {
    if (!haveProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
    const fs::path video = m_dir / "walk.mp4";
    const RunResult r = run({"--headless", "--out", (m_dir / "frames").string(), "--size", "32x24", "--fps", "2", "--video", video.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_TRUE(fs::exists(video));
    EXPECT_GT(fs::file_size(video), 100u);
}

}  // namespace
}  // namespace tessera::app::test
