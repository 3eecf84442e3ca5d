// The windowed viewer under Xvfb (lavapipe): --screenshot opens the window, renders a few
// frames with the debug panel open and saves the last swapchain image. The PNG must have
// the window's size, show the panel (its pixels differ from the scene's) and the rendered
// scene beside it, and the run must be clean under the validation layers (synchronisation
// checks on). The screenshot is kept in TESSERA_TEST_OUTPUT_DIR/screenshots/.
#include "FakeRenderer.h"
#include "ViewerTestUtil.h"

namespace tessera::app::test {
namespace {

constexpr int kWidth = 640, kHeight = 400;

bool isScene(const uint8_t* p) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(FakeRenderer::kSceneRgb[c])) > 2) return false;
    return true;
}

TEST(Screenshot, WindowShowsThePanelOverTheScene) {
    if (!haveProgram("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    const fs::path dir = scratchDir("screenshot");
    const fs::path shot = dir / "fake-view.png";
    const std::string command = fmt::format(
        "xvfb-run -a -s {} {}", shellQuote("-screen 0 1280x800x24"),
        commandLine(fs::path(TESSERA_BIN_DIR) / "fake-view",
                    {fixturePackage().string(), "--screenshot", shot.string(), "--size",
                     fmt::format("{}x{}", kWidth, kHeight), "--validation"}));
    const RunResult r = runCommand(command);
    if (r.output.find("no Vulkan device") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.output;

    const Png png = readPng(shot);
    ASSERT_EQ(png.width, kWidth) << r.output;
    ASSERT_EQ(png.height, kHeight);
    // The panel sits at the top left; the scene fills the rest of the window.
    int panelPixels = 0, scenePixels = 0;
    for (int y = 20; y < 200; ++y)
        for (int x = 20; x < 200; ++x) panelPixels += isScene(png.at(x, y)) ? 0 : 1;
    for (int y = 0; y < kHeight; ++y)
        for (int x = kWidth - 150; x < kWidth; ++x) scenePixels += isScene(png.at(x, y)) ? 1 : 0;
    EXPECT_GT(panelPixels, 180 * 180 * 9 / 10) << "the panel is not where it should be";
    EXPECT_EQ(scenePixels, 150 * kHeight) << "the scene does not fill the window beside the panel";

    const fs::path artifacts = fs::path(TESSERA_TEST_OUTPUT_DIR) / "screenshots";
    fs::create_directories(artifacts);
    fs::copy_file(shot, artifacts / "fake-view.png", fs::copy_options::overwrite_existing);
    std::cout << "screenshot: " << (artifacts / "fake-view.png").string() << "\n";
}

}  // namespace
}  // namespace tessera::app::test
