// tessera-view's bad-input handling, run as a program: a missing, corrupt, truncated or
// unknown-version package and a bad path file give exit code 1 and one "error: <file>: ..."
// line, before any GPU work. Runs the real tessera-view and fake-view (the same program
// over a stand-in renderer).
#include "format/PackageTestUtil.h"
#include "ViewerTestUtil.h"

namespace tessera::app::test {
namespace {

class ViewerCli : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        m_program = fs::path(TESSERA_BIN_DIR) / GetParam();
        if (!fs::exists(m_program)) GTEST_FAIL() << m_program << " is not built";
        m_dir = scratchDir(fmt::format("cli-{}-{}", GetParam(), ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    }
    RunResult run(const std::vector<std::string>& args) const { return runCommand(commandLine(m_program, args)); }

    // Exit code 1 and exactly one line: "error: <file>: ...<expected>...".
    void expectError(const RunResult& r, const fs::path& file, const std::string& expected) const {
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_EQ(r.output.rfind(fmt::format("error: {}: ", file.string()), 0), 0u) << r.output;
        EXPECT_NE(r.output.find(expected), std::string::npos) << r.output << " (expected '" << expected << "')";
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }

    fs::path m_program, m_dir;
};

TEST_P(ViewerCli, MissingPackage) {
    const fs::path missing = m_dir / "missing.tpk";
    expectError(run({missing.string(), "--headless", "--out", (m_dir / "out").string()}), missing, "no such file");
    expectError(run({missing.string()}), missing, "no such file");
}

TEST_P(ViewerCli, CorruptPackage) {
    const fs::path corrupt = m_dir / "corrupt.tpk";
    std::vector<std::byte> garbage(4096);
    for (size_t i = 0; i < garbage.size(); ++i) garbage[i] = std::byte((i * 131 + 7) & 0xff);
    writeBytes(corrupt, garbage);
    const RunResult r = run({corrupt.string(), "--headless", "--out", (m_dir / "out").string()});
    expectError(r, corrupt, "");
    EXPECT_FALSE(fs::exists(m_dir / "out" / "frame_0000.png"));
}

TEST_P(ViewerCli, TruncatedPackage) {
    const std::vector<std::byte> bytes = readBytes(fixturePackage());
    ASSERT_GT(bytes.size(), 200u);
    for (size_t length : {size_t{0}, size_t{10}, size_t{100}, bytes.size() / 2, bytes.size() - 1}) {
        const fs::path cut = m_dir / ("cut-" + std::to_string(length) + ".tpk");
        writeBytes(cut, std::vector<std::byte>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length)));
        expectError(run({cut.string(), "--headless", "--out", (m_dir / "out").string()}), cut, "");
    }
}

TEST_P(ViewerCli, UnknownMajorVersion) {
    std::vector<std::byte> bytes = readBytes(fixturePackage());
    format::FileHeader h = format::testing::headerOf(bytes);
    h.major = 9;
    format::testing::reseal(bytes, h);
    const fs::path future = m_dir / "future.tpk";
    writeBytes(future, bytes);
    expectError(run({future.string(), "--headless", "--out", (m_dir / "out").string()}), future,
                "version 9.0 is not supported");
}

TEST_P(ViewerCli, BadPathJson) {
    const fs::path path = m_dir / "path.json";
    std::ofstream(path) << "{ \"keyframes\": [ { \"time\": 0, ";
    expectError(run({fixturePackage().string(), "--headless", "--out", (m_dir / "out").string(), "--path", path.string()}),
                path, "not valid JSON");
    std::ofstream(path) << R"({"keyframes": [{"time": 0, "fov_y": 60, "position": [1, 2], "orientation": [1, 0, 0, 0]}]})";
    expectError(run({fixturePackage().string(), "--headless", "--out", (m_dir / "out").string(), "--path", path.string()}),
                path, "keyframes[0].position: expected an array of 3 numbers");
    const fs::path missing = m_dir / "no-such-path.json";
    expectError(run({fixturePackage().string(), "--headless", "--out", (m_dir / "out").string(), "--path", missing.string()}),
                missing, "");
}

TEST_P(ViewerCli, OptionsThatNeedEachOther) {
    const RunResult noOut = run({fixturePackage().string(), "--headless"});
    EXPECT_EQ(noOut.exitCode, 1) << noOut.output;
    EXPECT_NE(noOut.output.find("--headless needs --out"), std::string::npos) << noOut.output;
    const RunResult size = run({fixturePackage().string(), "--headless", "--out", m_dir.string(), "--size", "12by4"});
    EXPECT_EQ(size.exitCode, 1) << size.output;
    EXPECT_NE(size.output.find("--size: expected WxH"), std::string::npos) << size.output;
    const std::string pkg = fixturePackage().string();
    const std::vector<std::pair<std::vector<std::string>, std::string>> pairs{
        {{pkg, "--report", m_dir.string()}, "--report DIR goes with --eval"},
        {{pkg, "--json", "x.json"}, "--json FILE goes with --eval or --bench"},
        {{pkg, "--bench", "--plot", "x.png", "--eval"}, "use either --eval or --bench"},
        {{pkg, "--plot", "x.png"}, "--plot FILE goes with --bench"},
        {{pkg, "--render-scale", "0.5"}, "--render-scale goes with --eval"},
        {{pkg, "--eval", "--size", "64x48"}, "--eval renders each held-out camera at its photo's size"},
        {{pkg, "--eval", "--headless", "--out", m_dir.string()}, "--eval renders the held-out cameras on its own"},
        {{pkg, "--eval", "--no-fill"}, "--eval scores the hole-filled renders: drop --no-fill"},
        {{pkg, "--bench", "--no-fill"}, "--bench times the whole frame, hole fill included"}};
    for (const auto& [args, message] : pairs) {
        const RunResult r = run(args);
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << message << "\n" << r.output;
    }
    const RunResult blend = run({fixturePackage().string(), "--blend-views", "9"});
    EXPECT_NE(blend.exitCode, 0) << blend.output;
    EXPECT_NE(blend.output.find("--blend-views"), std::string::npos) << blend.output;
    const RunResult bothWarps = run({fixturePackage().string(), "--cpu-warp", "--device-warp"});
    EXPECT_EQ(bothWarps.exitCode, 1) << bothWarps.output;
    EXPECT_NE(bothWarps.output.find("either --cpu-warp or --device-warp"), std::string::npos) << bothWarps.output;
    const RunResult moreThanDrawn = run({fixturePackage().string(), "--blend-views", "5", "--layers", "4"});
    EXPECT_EQ(moreThanDrawn.exitCode, 1) << moreThanDrawn.output;
    EXPECT_NE(moreThanDrawn.output.find("more than the 4 layers drawn"), std::string::npos) << moreThanDrawn.output;
    for (const char* layers : {"0", "9", "3x", "many"}) {
        const RunResult r = run({fixturePackage().string(), "--layers", layers});
        EXPECT_NE(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find(fmt::format("--layers: '{}' is neither a layer count from 1 to 8 nor auto", layers)),
                  std::string::npos)
            << r.output;
    }
    const RunResult mode = run({fixturePackage().string(), "--mode", "photo"});
    EXPECT_NE(mode.exitCode, 0) << mode.output;
    EXPECT_NE(mode.output.find("--mode"), std::string::npos) << mode.output;
}

TEST_P(ViewerCli, HelpListsModesAndDefaults) {
    const RunResult r = run({"--help"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* needle : {"--headless", "--path", "--camera-of", "--screenshot", "--video", "--gpu-budget",
                               "--eval", "--report", "--json", "--bench", "--frames", "--no-fill", "--blend-views", "--layers N|auto",
                               "selective", "1024", "WASD", "F1"})
        EXPECT_NE(r.output.find(needle), std::string::npos) << needle << "\n" << r.output;
}

TEST_P(ViewerCli, NoVulkanDriverSaysWhatToInstall) {
    // The loader finds no driver at all: the message points at scripts/setup.
    const RunResult r = runCommand("VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json " +
                                   commandLine(m_program, {fixturePackage().string(), "--headless", "--out", m_dir.string()}));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.output.rfind("error: vulkan: ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find("install the packages scripts/setup installs"), std::string::npos) << r.output;
}

TEST_P(ViewerCli, NoDisplaySaysToUseHeadless) {
    const RunResult r = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + commandLine(m_program, {fixturePackage().string()}));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.output.rfind("error: ", 0), 0u) << r.output;
    EXPECT_NE(r.output.find("--headless"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Programs, ViewerCli, ::testing::Values("tessera-view", "fake-view"),
                         [](const auto& p) { return p.param == "fake-view" ? std::string("Fake") : std::string("Real"); });

}  // namespace
}  // namespace tessera::app::test
