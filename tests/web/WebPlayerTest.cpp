// The web player in a real browser: the synthetic street exported (tessera-bake export-web),
// served on 127.0.0.1 and rendered in headless Chromium by scripts/web-render, against the
// Vulkan renderer (tessera-view --headless on lavapipe) and against the held-out photos as
// tessera-view --eval scores them; a corrupt view file, a truncated head and a package of
// another version each end in the page's error line, not a hang or a frame. Skips, saying
// why, where Chromium, node's puppeteer-core or the built player is missing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <span>
#include <fstream>
#include <map>

#include "WebTestScene.h"
#include "app/ViewerTestUtil.h"
#include "tessera/core/Hash.h"
#include "tessera/eval/ImageMetrics.h"
#include "tessera/format/ChunkLayouts.h"

namespace tessera::web::test {
namespace {

using app::test::commandLine;
using app::test::haveProgram;
using app::test::Png;
using app::test::readBytes;
using app::test::readPng;
using app::test::RunResult;
using app::test::runCommand;
using app::test::writeBytes;

const fs::path kChromium = "/usr/bin/chromium";
const fs::path kPlayer = fs::path(TESSERA_BIN_DIR) / ".." / "share" / "tessera" / "web" / "player";
const fs::path kWebRender = fs::path(TESSERA_SOURCE_DIR) / "scripts" / "web-render";

// Why the browser test cannot run here; empty when it can.
std::string missingPrerequisite() {
    if (!fs::exists(kChromium)) return kChromium.string() + " is not installed (scripts/setup installs it)";
    if (!haveProgram("node")) return "node is not installed (scripts/setup installs it)";
    if (!fs::exists(fs::path(TESSERA_SOURCE_DIR) / "web" / "node_modules" / "puppeteer-core"))
        return "web/node_modules has no puppeteer-core (scripts/setup runs npm ci in web/)";
    if (!fs::exists(kPlayer / "index.html"))
        return "the web player is not built (" + kPlayer.lexically_normal().string() +
               " has no index.html; it needs emscripten, TESSERA_BUILD_WEB)";
    return {};
}

eval::Image toImage(const Png& png) { return eval::Image(png.width, png.height, png.rgba); }

struct Exported {
    fs::path site;
    std::string error;
};

// The scene exported with the built player, once per process.
const Exported& exported() {
    static const Exported e = [] {
        Exported out;
        out.site = webTestScene().dir / "site";
        const RunResult r = runCommand(commandLine(fs::path(TESSERA_BIN_DIR) / "tessera-bake",
                                                   {"export-web", webTestScene().package.string(), "--out",
                                                    out.site.string()}));
        if (r.exitCode != 0) out.error = r.output;
        return out;
    }();
    return e;
}

class WebPlayer : public ::testing::Test {
protected:
    void SetUp() override {
        if (const std::string why = missingPrerequisite(); !why.empty()) GTEST_SKIP() << why;
        ASSERT_TRUE(webTestScene().error.empty()) << webTestScene().error;
        ASSERT_TRUE(exported().error.empty()) << exported().error;
        m_dir = webTestScene().dir / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    static RunResult webRender(const fs::path& site, const std::string& camera, const fs::path& png,
                               std::vector<std::string> extra = {}) {
        std::vector<std::string> args{site.string(), "--camera-of", camera, "--out", png.string(),
                                      "--timeout", "240"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runCommand(commandLine(kWebRender, args));
    }
    static RunResult view(std::vector<std::string> args) {
        args.insert(args.begin(), webTestScene().package.string());
        return runCommand(commandLine(fs::path(TESSERA_BIN_DIR) / "tessera-view", args));
    }
    // A copy of the exported folder to damage.
    fs::path copyOfSite(const std::string& name) const {
        const fs::path copy = m_dir / name;
        fs::copy(exported().site, copy, fs::copy_options::recursive);
        return copy;
    }
    fs::path m_dir;
};

// The page's frame of each held-out camera against tessera-view's of the same camera, and
// the page's held-out PSNR against --eval's.
TEST_F(WebPlayer, HeldOutCamerasMatchTheVulkanRendererAndItsEval) {
    const fs::path evalJson = m_dir / "eval.json";
    const RunResult evalRun = view({"--eval", "--json", evalJson.string()});
    ASSERT_EQ(evalRun.exitCode, 0) << evalRun.output;
    std::ifstream evalFile(evalJson);
    const nlohmann::json eval = nlohmann::json::parse(evalFile, nullptr, false);
    ASSERT_TRUE(eval.is_object() && eval.contains("views")) << evalRun.output;
    std::map<std::string, double> evalPsnr;
    for (const auto& v : eval["views"]) evalPsnr[v["name"].get<std::string>()] = v["psnr"]["selective"].get<double>();

    double pageSum = 0, evalSum = 0;
    for (const HeldOut& test : webTestScene().heldOut) {
        const fs::path pagePng = m_dir / ("page-" + test.name);
        const RunResult page = webRender(exported().site, test.name, pagePng);
        ASSERT_EQ(page.exitCode, 0) << page.output;
        std::cout << page.output;
        const fs::path vulkanDir = m_dir / ("vulkan-" + test.name);
        const RunResult vulkan = view({"--headless", "--camera-of", test.name, "--out", vulkanDir.string()});
        ASSERT_EQ(vulkan.exitCode, 0) << vulkan.output;

        const Png pageFrame = readPng(pagePng);
        const Png vulkanFrame = readPng(vulkanDir / "frame_0000.png");
        const Png photo = readPng(test.photo);
        ASSERT_GT(pageFrame.width, 0) << pagePng;
        ASSERT_GT(vulkanFrame.width, 0);
        ASSERT_GT(photo.width, 0) << test.photo;
        const auto toVulkan = eval::psnr(toImage(pageFrame), toImage(vulkanFrame));
        ASSERT_TRUE(toVulkan) << toVulkan.error().message;
        const auto toPhoto = eval::psnr(toImage(pageFrame), toImage(photo));
        ASSERT_TRUE(toPhoto) << toPhoto.error().message;
        ASSERT_TRUE(evalPsnr.contains(test.name)) << test.name << "\n" << evalRun.output;
        std::cout << test.name << ": page vs tessera-view " << *toVulkan << " dB; page vs photo " << *toPhoto
                  << " dB, --eval " << evalPsnr[test.name] << " dB\n";
        EXPECT_GE(*toVulkan, 35.0) << test.name << ": the page's frame is not the Vulkan renderer's";
        pageSum += *toPhoto;
        evalSum += evalPsnr[test.name];
    }
    const double n = static_cast<double>(webTestScene().heldOut.size());
    ASSERT_GT(n, 0);
    EXPECT_NEAR(pageSum / n, evalSum / n, 0.3) << "the page's held-out PSNR is not --eval's";
}

// A flipped byte in a view file: the chunk's hash fails in the page, which names it.
TEST_F(WebPlayer, ACorruptViewFileShowsItsError) {
    const fs::path site = copyOfSite("corrupt-view");
    const fs::path file = site / "scene" / "view-00001.bin";
    std::vector<std::byte> bytes = readBytes(file);
    ASSERT_GT(bytes.size(), 16u);
    for (size_t i = bytes.size() / 3; i < bytes.size() / 3 + 8; ++i) bytes[i] ^= std::byte{0xa5};
    writeBytes(file, bytes);
    const RunResult r = webRender(site, webTestScene().heldOut.at(0).name, m_dir / "corrupt.png");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("page error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("view 1"), std::string::npos) << "the error does not name the view\n" << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "corrupt.png")) << "a frame was drawn from a corrupt view";
}

// A package of a major version this player does not read (its header checksum made good):
// the page names the version.
TEST_F(WebPlayer, AWrongVersionShowsItsError) {
    const fs::path site = copyOfSite("wrong-version");
    const fs::path file = site / "scene" / "head.bin";
    std::vector<std::byte> bytes = readBytes(file);
    ASSERT_GE(bytes.size(), sizeof(format::FileHeader));
    format::FileHeader header;
    std::memcpy(&header, bytes.data(), sizeof(header));
    header.major = static_cast<uint16_t>(header.major + 1);
    header.headerHash = 0;
    header.headerHash = hash64(std::as_bytes(std::span(&header, 1)));
    std::memcpy(bytes.data(), &header, sizeof(header));
    writeBytes(file, bytes);
    const RunResult r = webRender(site, webTestScene().heldOut.at(0).name, m_dir / "version.png");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("page error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("version"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "version.png"));
}

// head.bin cut short: the page refuses the package before drawing anything.
TEST_F(WebPlayer, ATruncatedHeadShowsItsError) {
    const fs::path site = copyOfSite("truncated-head");
    const fs::path file = site / "scene" / "head.bin";
    std::vector<std::byte> bytes = readBytes(file);
    bytes.resize(bytes.size() / 2);
    writeBytes(file, bytes);
    const RunResult r = webRender(site, webTestScene().heldOut.at(0).name, m_dir / "truncated.png");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("page error:"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("no frame after"), std::string::npos) << "the page hung\n" << r.output;
    EXPECT_FALSE(fs::exists(m_dir / "truncated.png"));
}

}  // namespace
}  // namespace tessera::web::test
