// tessera-edit under Xvfb (lavapipe): --screenshot opens the baked package with the overlay
// on view 0 and the novel view, renders a few frames and saves the window. With the tint
// opacity at 1, the overlay's pixels inside each superpixel must carry exactly the colour of
// the label the package gives that superpixel; the novel view must show a rendered scene;
// the run must be clean under the validation layers. A bad package gives an error line and
// a screenshot of the still-running editor with its error dialog, and exit status 1.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "EditorProcess.h"
#include "EditorTestPackage.h"
#include "tessera/editor/EditorScene.h"
#include "tessera/editor/Overlay.h"

namespace fs = std::filesystem;

namespace tessera::editor {
namespace {

std::string editCommand(const fs::path& package, const fs::path& shot) {
    return editorCommand(fmt::format("'{}' --screenshot '{}' --overlay-opacity 1", package.string(), shot.string()));
}

CommandResult run(const std::string& command) { return runCommand(command); }

TEST(EditScreenshot, OverlayCarriesThePackagesLabelColours) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    ASSERT_TRUE(testPackage().error.empty()) << testPackage().error;
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "editor-screenshot";
    fs::create_directories(dir);
    const fs::path shot = dir / "editor.png";
    fs::remove(shot);
    const CommandResult r = run(editCommand(testPackage().package, shot));
    if (r.output.find("no Vulkan device") != std::string::npos) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.output;

    std::smatch m;
    const std::regex overlayLine(R"(overlay: view 0 at (\d+) (\d+) size (\d+) (\d+) image (\d+) (\d+))");
    ASSERT_TRUE(std::regex_search(r.output, m, overlayLine)) << r.output;
    const int ox = std::stoi(m[1]), oy = std::stoi(m[2]), ow = std::stoi(m[3]), oh = std::stoi(m[4]);
    const Png png = readPng(shot);
    ASSERT_EQ(png.w, 1280) << r.output;
    ASSERT_EQ(png.h, 800);

    auto scene = EditorScene::open(testPackage().package);
    ASSERT_TRUE(scene.ok());
    auto view = (*scene)->view(0);
    ASSERT_TRUE(view.ok());
    const ViewData& d = **view;
    ASSERT_EQ(std::stoi(m[5]), d.width);
    const auto& labels = (*scene)->storedLabels()[0];
    // Pixels 2 away from any other superpixel (no boundary line, no filtering across).
    std::array<int, format::kLabelCount> checked{}, matched{};
    for (int y = 2; y < d.height - 2; y += 3)
        for (int x = 2; x < d.width - 2; x += 3) {
            const uint32_t id = d.labelMap.ids[size_t(y) * size_t(d.width) + size_t(x)];
            bool interior = true;
            for (int dy = -2; dy <= 2 && interior; ++dy)
                for (int dx = -2; dx <= 2; ++dx)
                    interior = interior && d.labelMap.ids[size_t(y + dy) * size_t(d.width) + size_t(x + dx)] == id;
            if (!interior) continue;
            const int sx = ox + int((x + 0.5) * ow / d.width), sy = oy + int((y + 0.5) * oh / d.height);
            const uint8_t* p = png.at(sx, sy);
            const Rgb want = labelColour(static_cast<format::RenderLabel>(labels[id]));
            ++checked[labels[id]];
            bool same = true;
            for (int c = 0; c < 3; ++c) same = same && std::abs(int(p[c]) - int(want[size_t(c)])) <= 1;
            matched[labels[id]] += same ? 1 : 0;
        }
    for (size_t l = 0; l < format::kLabelCount; ++l) {
        std::cout << "label " << l << ": " << matched[size_t(l)] << " of " << checked[size_t(l)] << " pixels\n";
        EXPECT_EQ(matched[size_t(l)], checked[size_t(l)]) << "label " << l;
    }
    EXPECT_GT(checked[0] + checked[1] + checked[2] + checked[3], 100);
    EXPECT_GT(checked[0] * checked[2], 0) << "the scene should have FPLAN and SWARP superpixels";

    // The novel view shows a rendered scene, not a flat colour.
    const std::regex novelLine(R"(novel: at (\d+) (\d+) size (\d+) (\d+))");
    ASSERT_TRUE(std::regex_search(r.output, m, novelLine)) << r.output;
    const int nx = std::stoi(m[1]), ny = std::stoi(m[2]), nw = std::stoi(m[3]), nh = std::stoi(m[4]);
    double sum = 0, sq = 0, n = 0;
    for (int y = ny + 2; y < ny + nh - 2 && y < png.h; y += 2)
        for (int x = nx + 2; x < nx + nw - 2 && x < png.w; x += 2) {
            const double g = png.at(x, y)[1];
            sum += g, sq += g * g, n += 1;
        }
    ASSERT_GT(n, 1000);
    EXPECT_GT(std::sqrt(sq / n - (sum / n) * (sum / n)), 10.0);
    // A screenshot is of the full-size novel view: dynamic resolution is off.
    const std::regex renderedLine(R"(novel: at \d+ \d+ size (\d+) (\d+) rendered (\d+)x(\d+))");
    ASSERT_TRUE(std::regex_search(r.output, m, renderedLine)) << r.output;
    EXPECT_EQ(std::stoi(m[3]), std::stoi(m[1]));
    EXPECT_EQ(std::stoi(m[4]), std::stoi(m[2]));
    EXPECT_EQ(r.output.find("dynamic resolution:"), std::string::npos) << r.output;

    const fs::path artifacts = fs::path(TESSERA_TEST_OUTPUT_DIR) / "screenshots";
    fs::create_directories(artifacts);
    fs::copy_file(shot, artifacts / "tessera-edit.png", fs::copy_options::overwrite_existing);
    std::cout << "screenshot: " << (artifacts / "tessera-edit.png").string() << "\n";
}

TEST(EditScreenshot, HelpNamesTheDynamicResolutionFlags) {
    const std::string edit = (fs::path(TESSERA_BIN_DIR) / "tessera-edit").string();
    const CommandResult help = run(fmt::format("'{}' --help", edit));
    EXPECT_EQ(help.exitCode, 0) << help.output;
    for (const char* flag : {"--target-fps", "--no-dynamic-resolution"})
        EXPECT_NE(help.output.find(flag), std::string::npos) << flag << " missing from:\n" << help.output;
    const CommandResult bad = run(fmt::format("'{}' --target-fps 0", edit));
    EXPECT_NE(bad.exitCode, 0) << bad.output;
    EXPECT_NE(bad.output.find("--target-fps"), std::string::npos) << bad.output;
}

TEST(EditScreenshot, BadPackageShowsAnErrorAndKeepsRunning) {
    if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "editor-screenshot";
    fs::create_directories(dir);
    const fs::path bad = dir / "corrupt.tpk";
    std::ofstream(bad) << "this is not a scene package";
    const fs::path shot = dir / "error.png";
    fs::remove(shot);
    const CommandResult r = run(editCommand(bad, shot));
    if (r.output.find("no Vulkan device") != std::string::npos) GTEST_SKIP() << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("corrupt.tpk"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(shot)) << "the editor did not keep running after the error";
    const fs::path artifacts = fs::path(TESSERA_TEST_OUTPUT_DIR) / "screenshots";
    fs::create_directories(artifacts);
    if (fs::exists(shot)) fs::copy_file(shot, artifacts / "tessera-edit-error.png", fs::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace tessera::editor
