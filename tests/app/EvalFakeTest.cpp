// --eval's logic through the whole program, in-process over the stand-in renderer: its one
// held-out camera records a photo written here, equal to what the fake renders except red
// +9, so every mode's PSNR is known exactly (MSE 81 / 3). Checks the JSON, the table, the
// report's files, and the errors for a missing or wrongly sized photo. Needs a Vulkan
// device (lavapipe); skips without one.
#include <stb_image_write.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "FakeRenderer.h"
#include "ViewerTestUtil.h"
#include "tessera/app/ViewerMain.h"
#include "tessera/eval/ImageMetrics.h"
#include "vulkan/VulkanFixture.h"

namespace tessera::app::test {
namespace {

// The fake's held-out camera (80x60), as FakeRenderer sets it up.
ibr::Camera heldOutCamera() {
    const ibr::Intrinsics in{50, 50, 40, 30, 80, 60};
    return ibr::Camera(in, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.5, 0, 0));
}

class EvalFake : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string reason = vk::test::vulkanUnavailableReason();
        if (!reason.empty()) GTEST_SKIP() << "no Vulkan here: " << reason;
        m_dir = scratchDir(fmt::format(
            "eval-{}", ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    }
    // Runs tessera-view's program with a fake whose held-out photo is `photo`.
    int view(const fs::path& photo, std::vector<std::string> args) const {
        args.insert(args.begin(), {"tessera-view", fixturePackage().string(), "--eval", "-q"});
        std::vector<const char*> argv;
        for (const auto& a : args) argv.push_back(a.c_str());
        return runViewer(
            static_cast<int>(argv.size()), argv.data(),
            [photo](vk::Device& device, const fs::path&, const renderer::RendererOptions&) {
                return Result<std::unique_ptr<renderer::Renderer>>(
                    std::unique_ptr<renderer::Renderer>(new FakeRenderer(device, photo)));
            });
    }
    // The fake's render of its held-out camera with red raised by `redOffset`, as a PNG.
    fs::path writePhoto(const std::string& name, int redOffset, int width = 80,
                        int height = 60) const {
        ibr::Camera camera = heldOutCamera();
        if (width != 80)
            camera = ibr::Camera(camera.intrinsics().scaled(width, height), camera.rotation(),
                                 camera.translation());
        std::vector<uint8_t> pixels = FakeRenderer::pixelsFor(camera);
        for (size_t i = 0; i < pixels.size(); i += 4)
            pixels[i] = static_cast<uint8_t>(pixels[i] + redOffset);
        const fs::path path = m_dir / name;
        stbi_write_png(path.string().c_str(), width, height, 4, pixels.data(), width * 4);
        return path;
    }
    fs::path m_dir;
};

TEST_F(EvalFake, JsonTableAndReportHoldTheKnownScores) {
    const fs::path photo = writePhoto("held_out.png", 9);
    const fs::path json = m_dir / "eval.json", report = m_dir / "report";
    ASSERT_EQ(view(photo, {"--json", json.string(), "--report", report.string()}), 0);

    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(keys, (std::vector<std::string>{"device", "frame_ms", "mean", "size", "views"}));
    ASSERT_EQ(j["views"].size(), 1u);
    EXPECT_EQ(j["views"][0]["name"], "held_out");
    EXPECT_EQ(j["size"], nlohmann::json({80, 60}));
    EXPECT_FALSE(j["device"].get<std::string>().empty());

    // The expected SSIM from the metric itself on the same two images.
    const eval::Image render(80, 60, FakeRenderer::pixelsFor(heldOutCamera()));
    const Png png = readPng(photo);
    const double expectedSsim = *eval::ssim(render, eval::Image(png.width, png.height, png.rgba));
    const double expectedPsnr = 10 * std::log10(255.0 * 255.0 / 27.0);
    for (const char* mode : {"selective", "fplan", "plan", "swarp"}) {
        EXPECT_NEAR(j["views"][0]["psnr"][mode].get<double>(), expectedPsnr, 1e-9) << mode;
        EXPECT_NEAR(j["mean"]["psnr"][mode].get<double>(), expectedPsnr, 1e-9) << mode;
        EXPECT_NEAR(j["views"][0]["ssim"][mode].get<double>(), expectedSsim, 1e-12) << mode;
        EXPECT_LT(j["views"][0]["ssim"][mode].get<double>(), 1.0) << mode;
        // The fake has no holes: all covered.
        EXPECT_DOUBLE_EQ(j["views"][0]["holes"][mode].get<double>(), 0.0) << mode;
        EXPECT_DOUBLE_EQ(j["views"][0]["coverage"][mode].get<double>(), 1.0) << mode;
        EXPECT_GT(j["frame_ms"][mode].get<double>(), 0.0) << mode;
    }

    for (const char* file : {"index.html", "psnr.png", "eval.json", "sheet_00_held_out.png"})
        EXPECT_TRUE(fs::exists(report / file)) << file;
    // Every mode's render at full size, filled and unfilled, for outside scoring tools.
    for (const char* mode : {"selective", "fplan", "plan", "swarp"})
        for (const char* file : {"held_out.png", "held_out_nofill.png"}) {
            const fs::path full = report / "full" / mode / file;
            ASSERT_TRUE(fs::exists(full)) << full;
            const Png written = readPng(full);
            EXPECT_EQ(written.width, 80) << full;
            EXPECT_EQ(written.height, 60) << full;
            EXPECT_EQ(written.rgba, render.pixels) << full;  // the fake renders every mode alike
        }
    const Png sheet = readPng(report / "sheet_00_held_out.png");
    EXPECT_GT(sheet.width, 4 * 80);  // four tiles a row
    EXPECT_GT(sheet.height, 2 * 60);
    EXPECT_GT(readPng(report / "psnr.png").width, 0);
    std::ifstream html(report / "index.html");
    const std::string text((std::istreambuf_iterator<char>(html)),
                           std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(fmt::format("{:.2f}", expectedPsnr)), std::string::npos);
    EXPECT_NE(text.find("sheet_00_held_out.png"), std::string::npos);
}

// --render-scale 0.5: the views are rendered at 40x30 and upscaled bilinearly to the photo's
// 80x60 before scoring; the report's full-size renders are the upscaled ones.
TEST_F(EvalFake, RenderScaleScoresTheUpscaledRender) {
    const fs::path photo = writePhoto("held_out.png", 9);
    const fs::path json = m_dir / "eval.json", report = m_dir / "report";
    ASSERT_EQ(view(photo, {"--render-scale", "0.5", "--json", json.string(), "--report",
                           report.string()}),
              0);
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_DOUBLE_EQ(j["render_scale"].get<double>(), 0.5);
    EXPECT_EQ(j["size"], nlohmann::json({80, 60}));  // the photos' size, as before
    const ibr::Camera c = heldOutCamera();
    const ibr::Camera half(c.intrinsics().scaled(40, 30), c.rotation(), c.translation());
    const eval::Image upscaled =
        eval::resizeBilinear(eval::Image(40, 30, FakeRenderer::pixelsFor(half)), 80, 60);
    const Png png = readPng(photo);
    const eval::Image photoImage(png.width, png.height, png.rgba);
    const double expectedPsnr = *eval::psnr(upscaled, photoImage);
    const double fullPsnr = 10 * std::log10(255.0 * 255.0 / 27.0);
    EXPECT_LT(expectedPsnr, fullPsnr);  // the fake's pattern loses detail at half size
    for (const char* mode : {"selective", "fplan", "plan", "swarp"}) {
        EXPECT_NEAR(j["views"][0]["psnr"][mode].get<double>(), expectedPsnr, 1e-9) << mode;
        EXPECT_NEAR(j["views"][0]["ssim"][mode].get<double>(), *eval::ssim(upscaled, photoImage), 1e-12)
            << mode;
        const Png written = readPng(report / "full" / mode / "held_out.png");
        EXPECT_EQ(written.width, 80) << mode;
        EXPECT_EQ(written.rgba, upscaled.pixels) << mode;
    }
}

TEST_F(EvalFake, MissingOrMisSizedPhotoIsAClearError) {
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    const int missing = view(m_dir / "nowhere.png", {});
    const int wrongSize =
        view(writePhoto("small.png", 0, 40, 30), {"--json", (m_dir / "x.json").string()});
    const std::string output =
        testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
    EXPECT_EQ(missing, 1);
    EXPECT_NE(output.find("not found (looked at " + (m_dir / "nowhere.png").string()), std::string::npos) << output;
    EXPECT_EQ(wrongSize, 1);
    EXPECT_NE(output.find("small.png: the held-out photo is 40x30 but its camera ('held_out'"),
              std::string::npos)
        << output;
    EXPECT_FALSE(fs::exists(m_dir / "x.json")) << "no JSON on failure";
}

}  // namespace
}  // namespace tessera::app::test
