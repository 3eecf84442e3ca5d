// tessera-view on a real (tiny) scene: a synthetic capture baked in the test, rendered by
// the real renderer through the program. Headless: the default walkthrough's numbered
// frames, --camera-of an input and a held-out view, modes and the label tint; windowed
// under Xvfb: the screenshot shows the panel and, beside it, the same pixels the headless
// run renders for that camera. All under the validation layers.
#include <nlohmann/json.hpp>

#include "ViewerTestUtil.h"
#include "bake/Bake.h"
#include "support/SynthTestCapture.h"
#include "synth/SynthCapture.h"
#include "tessera/format/PackageReader.h"

namespace tessera::app::test {
namespace {

struct Scene {
    fs::path package;
    std::string error;
    std::vector<std::string> views;  // input view names
    std::string heldOut;             // a held-out camera's name
    int heldOutWidth = 0, heldOutHeight = 0;
};

const Scene& scene() {
    static const Scene s = [] {
        Scene out;
        const fs::path dir = tessera::test::processFolder("viewer-scene", "scene");
        const auto capture = tessera::test::synthTestCapture(
            {.views = 4, .testViews = 1, .width = 192, .height = 128, .samples = 1, .seed = 1}, dir);
        if (!capture) {
            out.error = capture.error().message;
            return out;
        }
        out.package = dir / "scene.tpk";
        if (auto r = baker::bakeCapture(*capture, out.package, {}); !r) {
            out.error = r.error().message;
            return out;
        }
        auto reader = format::PackageReader::open(out.package);
        if (!reader) {
            out.error = reader.error().message;
            return out;
        }
        for (uint32_t v = 0; v < reader->viewCount(); ++v) out.views.push_back(reader->camera(v)->name);
        const auto meta = *reader->metadata();
        const auto& test = meta.at("test_cameras").at(0);
        out.heldOut = test.at("name").get<std::string>();
        out.heldOutWidth = test.at("width").get<int>();
        out.heldOutHeight = test.at("height").get<int>();
        return out;
    }();
    return s;
}

constexpr const char* kModes[] = {"selective", "fplan", "plan", "swarp"};

nlohmann::json readJson(const fs::path& path) {
    std::ifstream in(path);
    if (!in) return nlohmann::json::object();
    return nlohmann::json::parse(in, nullptr, false);
}

class ViewerScene : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(scene().error.empty()) << scene().error;
        m_dir = scratchDir(fmt::format("scene-{}", ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    }
    static RunResult view(std::vector<std::string> args) {
        args.insert(args.begin(), scene().package.string());
        args.push_back("--validation");
        return runCommand(commandLine(fs::path(TESSERA_BIN_DIR) / "tessera-view", args));
    }
    static void expectClean(const RunResult& r) {
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find("validation: 0 errors, 0 warnings"), std::string::npos) << r.output;
    }
    fs::path m_dir;
};

// Standard deviation of the green channel: a rendered scene is not a flat colour.
double spread(const Png& png) {
    double sum = 0, sq = 0;
    const double n = static_cast<double>(png.width) * png.height;
    for (int y = 0; y < png.height; ++y)
        for (int x = 0; x < png.width; ++x) {
            const double g = png.at(x, y)[1];
            sum += g;
            sq += g * g;
        }
    return std::sqrt(std::max(0.0, sq / n - (sum / n) * (sum / n)));
}

TEST_F(ViewerScene, HeadlessDefaultWalkthroughWritesEveryFrame) {
    const RunResult r = view({"--headless", "--out", (m_dir / "walk").string(), "--size", "64x48", "--fps", "1"});
    expectClean(r);
    // Views 2 s apart: 2 (n - 1) s of path, one frame per second plus the first.
    const int frames = 2 * (static_cast<int>(scene().views.size()) - 1) + 1;
    for (int i = 0; i < frames; ++i) {
        const Png png = readPng(m_dir / "walk" / fmt::format("frame_{:04d}.png", i));
        ASSERT_EQ(png.width, 64) << i << "\n" << r.output;
        ASSERT_EQ(png.height, 48) << i;
        EXPECT_GT(spread(png), 5.0) << "frame " << i << " looks empty";
    }
    EXPECT_FALSE(fs::exists(m_dir / "walk" / fmt::format("frame_{:04d}.png", frames)));
}

TEST_F(ViewerScene, CameraOfHeldOutAndInputViews) {
    const RunResult held = view({"--headless", "--out", (m_dir / "held").string(), "--camera-of", scene().heldOut});
    expectClean(held);
    const Png png = readPng(m_dir / "held" / "frame_0000.png");
    EXPECT_EQ(png.width, scene().heldOutWidth);
    EXPECT_EQ(png.height, scene().heldOutHeight);
    EXPECT_GT(spread(png), 5.0);

    const std::string& input = scene().views.at(1);
    const RunResult plain = view({"--headless", "--out", (m_dir / "plain").string(), "--camera-of", input, "--mode", "fplan"});
    expectClean(plain);
    const RunResult tinted = view({"--headless", "--out", (m_dir / "tint").string(), "--camera-of", input, "--mode", "fplan", "--tint"});
    expectClean(tinted);
    const Png a = readPng(m_dir / "plain" / "frame_0000.png");
    const Png b = readPng(m_dir / "tint" / "frame_0000.png");
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    EXPECT_NE(a.rgba, b.rgba) << "--tint changed nothing";
}

// The debug panel is never in headless output unless asked; with --panel it covers the top
// left and leaves the rest of the frame exactly as rendered.
TEST_F(ViewerScene, HeadlessPanelOnlyWhenAsked) {
    const std::string& input = scene().views.at(0);
    const std::vector<std::string> common{"--headless", "--camera-of", input, "--size", "640x400"};
    auto args = [&](const char* out, bool panel) {
        std::vector<std::string> a = common;
        a.insert(a.end(), {"--out", (m_dir / out).string()});
        if (panel) a.push_back("--panel");
        return a;
    };
    expectClean(view(args("plain", false)));
    expectClean(view(args("panel", true)));
    const Png a = readPng(m_dir / "plain" / "frame_0000.png");
    const Png b = readPng(m_dir / "panel" / "frame_0000.png");
    ASSERT_EQ(a.width, 640);
    ASSERT_EQ(b.width, 640);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    int changedTopLeft = 0, changedRight = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const bool differs = !std::equal(a.at(x, y), a.at(x, y) + 3, b.at(x, y));
            if (x < 300 && y < 150) changedTopLeft += differs;
            if (x >= 460) changedRight += differs;
        }
    EXPECT_GT(changedTopLeft, 300 * 150 * 8 / 10) << "the panel is missing";
    EXPECT_EQ(changedRight, 0) << "the panel changed pixels outside its window";
}

TEST_F(ViewerScene, BenchRunsEveryModeCleanly) {
    const fs::path json = m_dir / "bench.json";
    const RunResult r = view({"--bench", "--frames", "4", "--size", "160x112", "--json", json.string()});
    expectClean(r);
    std::cout << r.output;
    for (const char* mode : {"\nselective ", "\nfplan ", "\nplan ", "\nswarp "})
        EXPECT_NE(r.output.find(mode), std::string::npos) << mode << r.output;
    // The JSON's keys and shape; no timing assertions (machine noise).
    const nlohmann::json j = readJson(json);
    for (const char* key : {"median_ms", "p90_ms", "speedup_vs_swarp", "device", "size", "frames"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["frames"], 4);
    EXPECT_EQ(j["layers"], 4);  // the street's cameras look the same way: --layers auto gives 4
    EXPECT_EQ(j["size"], nlohmann::json({160, 112}));
    for (const char* mode : kModes) EXPECT_TRUE(j["median_ms"][mode].is_number()) << mode;
    EXPECT_TRUE(j["speedup_vs_swarp"].is_number());
    EXPECT_GT(readPng(m_dir / "bench.png").width, 0);
}

// --layers auto: 4 layers where the capture's cameras look the same way (the street), 8 where
// they turn (the same street, each camera turned at random by up to 30 degrees: synth points
// every camera of a path the same way, so a turning capture is made with its jitter).
TEST_F(ViewerScene, LayersAutoFollowsHowTheCamerasTurn) {
    const RunResult street = view({"--headless", "--out", (m_dir / "street").string(), "--camera-of", scene().heldOut});
    expectClean(street);
    EXPECT_NE(street.output.find("4 layers a frame"), std::string::npos) << street.output;
    const RunResult chosen = view({"--headless", "--out", (m_dir / "chosen").string(), "--camera-of",
                                   scene().heldOut, "--layers", "3"});
    expectClean(chosen);
    EXPECT_EQ(chosen.output.find("layers a frame"), std::string::npos) << chosen.output;

    std::ifstream in(fs::path(TESSERA_SOURCE_DIR) / "assets/scenes/street.json");
    nlohmann::json recipe = nlohmann::json::parse(in);
    recipe["camera"]["jitterRotationDegrees"] = 15.0;  // clamped at 2 sigma
    const fs::path recipePath = m_dir / "turned.json";
    std::ofstream(recipePath) << recipe.dump();
    synth::SynthOptions options;
    options.out = m_dir / "turned";
    options.scene = recipePath.string();
    options.views = 6;
    options.testViews = 1;
    options.width = 96;
    options.height = 64;
    options.samples = 1;
    ASSERT_TRUE(synth::runSynth(options));
    const fs::path package = m_dir / "turned.tpk";
    ASSERT_TRUE(baker::bakeCapture(options.out, package, {}));
    const RunResult turned = runCommand(commandLine(fs::path(TESSERA_BIN_DIR) / "tessera-view",
                                                 {package.string(), "--bench", "--frames", "3", "--size", "64x48",
                                                  "--json", (m_dir / "turned-bench.json").string()}));
    ASSERT_EQ(turned.exitCode, 0) << turned.output;
    EXPECT_NE(turned.output.find("8 layers a frame"), std::string::npos) << turned.output;
    EXPECT_EQ(readJson(m_dir / "turned-bench.json")["layers"], 8);
}

// --eval on the synthetic capture's held-out camera: the JSON's keys and sane values, the
// report's files, the table on stdout, all validation-clean.
TEST_F(ViewerScene, EvalWritesJsonTableAndReport) {
    const fs::path json = m_dir / "eval.json", report = m_dir / "report";
    const RunResult r = view({"--eval", "--json", json.string(), "--report", report.string()});
    expectClean(r);
    std::cout << r.output;
    EXPECT_NE(r.output.find("best other mode"), std::string::npos) << r.output;
    const nlohmann::json j = readJson(json);
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"device", "frame_ms", "mean", "size", "views"}));  // sorted by nlohmann::json
    ASSERT_EQ(j["views"].size(), 1u);
    EXPECT_EQ(j["views"][0]["name"], scene().heldOut);
    EXPECT_EQ(j["size"], nlohmann::json({scene().heldOutWidth, scene().heldOutHeight}));
    EXPECT_FALSE(j["device"].get<std::string>().empty());
    for (const char* mode : kModes) {
        const double psnr = j["views"][0]["psnr"][mode].get<double>(), ssim = j["views"][0]["ssim"][mode].get<double>();
        const double holes = j["views"][0]["holes"][mode].get<double>();
        EXPECT_DOUBLE_EQ(j["views"][0]["coverage"][mode].get<double>(), 1.0 - holes) << mode;
        // A render of the scene, not noise and not the photo itself.
        EXPECT_GT(psnr, 12.0) << mode;
        EXPECT_LT(psnr, 50.0) << mode;
        EXPECT_GT(ssim, 0.2) << mode;
        EXPECT_LT(ssim, 1.0) << mode;
        EXPECT_GE(holes, 0.0) << mode;
        EXPECT_LT(holes, 0.5) << mode;
        EXPECT_DOUBLE_EQ(j["mean"]["psnr"][mode].get<double>(), psnr) << mode;  // one view
        EXPECT_GT(j["frame_ms"][mode].get<double>(), 0.0) << mode;
    }
    for (const char* file : {"index.html", "psnr.png", "eval.json"}) EXPECT_TRUE(fs::exists(report / file)) << file;
    const fs::path sheet = report / fmt::format("sheet_00_{}.png", fs::path(scene().heldOut).stem().string());
    EXPECT_GT(readPng(sheet).width, 4 * scene().heldOutWidth) << sheet;
}

// --report's full-size renders: per mode the scored render, alpha 255, and the
// same render unfilled, whose alpha-0 pixels are exactly the JSON's hole fraction, black,
// and everywhere else the scored render's pixels; `--headless --no-fill` gives the same
// unfilled picture of that camera.
TEST_F(ViewerScene, ReportHasFullSizeRendersFilledAndUnfilled) {
    const fs::path json = m_dir / "eval.json", report = m_dir / "report";
    expectClean(view({"--eval", "--json", json.string(), "--report", report.string()}));
    const nlohmann::json j = readJson(json);
    const std::string stem = fs::path(scene().heldOut).stem().string();
    const double pixels = double(scene().heldOutWidth) * scene().heldOutHeight;
    for (const char* mode : kModes) {
        const Png filled = readPng(report / "full" / mode / (stem + ".png"));
        const Png raw = readPng(report / "full" / mode / (stem + "_nofill.png"));
        ASSERT_EQ(filled.width, scene().heldOutWidth) << mode;
        ASSERT_EQ(filled.height, scene().heldOutHeight) << mode;
        ASSERT_EQ(raw.rgba.size(), filled.rgba.size()) << mode;
        size_t holes = 0, covered = 0, mismatched = 0, lit = 0;
        for (size_t i = 0; i < raw.rgba.size(); i += 4) {
            EXPECT_EQ(filled.rgba[i + 3], 255) << mode << " pixel " << i / 4;
            if (raw.rgba[i + 3] == 0) {
                ++holes;
                lit += raw.rgba[i] + raw.rgba[i + 1] + raw.rgba[i + 2] > 0;
            } else {
                ++covered;
                mismatched += !std::equal(&raw.rgba[i], &raw.rgba[i + 4], &filled.rgba[i]);
            }
        }
        EXPECT_NEAR(double(holes) / pixels, j["views"][0]["holes"][mode].get<double>(), 1e-12) << mode;
        EXPECT_GT(covered, holes) << mode;
        EXPECT_EQ(mismatched, 0u) << mode;
        EXPECT_EQ(lit, 0u) << mode << ": holes are black";
    }
    // The synthetic view has holes (the sky behind the street's ends), so the unfilled
    // render differs from the scored one.
    EXPECT_GT(j["views"][0]["holes"]["selective"].get<double>(), 0.0);
    const RunResult r =
        view({"--headless", "--out", (m_dir / "raw").string(), "--camera-of", scene().heldOut, "--no-fill"});
    expectClean(r);
    EXPECT_EQ(readPng(m_dir / "raw" / "frame_0000.png").rgba,
              readPng(report / "full" / "selective" / (stem + "_nofill.png")).rgba);
}

// --blend-views changes how many of the frame's layers blend per pixel: one view alone
// gives a different picture of the same camera than the default three, just as clean.
TEST_F(ViewerScene, BlendViewsChangesTheBlend) {
    for (const char* k : {"1", "3", "4"})
        expectClean(view({"--headless", "--out", (m_dir / k).string(), "--camera-of", scene().heldOut,
                          "--blend-views", k}));
    const Png one = readPng(m_dir / "1" / "frame_0000.png"), three = readPng(m_dir / "3" / "frame_0000.png"),
              four = readPng(m_dir / "4" / "frame_0000.png");
    ASSERT_EQ(one.rgba.size(), three.rgba.size());
    EXPECT_NE(one.rgba, three.rgba) << "--blend-views 1 changed nothing";
    EXPECT_NE(three.rgba, four.rgba) << "--blend-views 4 changed nothing";
    expectClean(view({"--headless", "--out", (m_dir / "default").string(), "--camera-of", scene().heldOut}));
    EXPECT_EQ(readPng(m_dir / "default" / "frame_0000.png").rgba, three.rgba) << "the default is 3";
}

// The quality regression test: on the synthetic capture, selective within 0.3 dB of the best
// single mode (mean PSNR over the held-out views), through the real program's --eval, since
// choosing a method per superpixel must never cost more than always using the best one.
TEST_F(ViewerScene, EvalSelectiveWithinBestMode) {
    const fs::path json = m_dir / "eval.json";
    expectClean(view({"--eval", "--json", json.string()}));
    const nlohmann::json mean = readJson(json)["mean"]["psnr"];
    double best = -1e9;
    std::string bestMode;
    for (const char* mode : {"fplan", "plan", "swarp"})
        if (mean[mode].get<double>() > best) {
            best = mean[mode].get<double>();
            bestMode = mode;
        }
    EXPECT_GE(mean["selective"].get<double>(), best - 0.3) << "selective " << mean["selective"] << " dB, best " << bestMode
                                                           << " " << best << " dB";
}

TEST_F(ViewerScene, ScreenshotShowsThePanelAndTheScene) {
    if (!haveProgram("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    constexpr int kWidth = 640, kHeight = 400;
    const std::string size = fmt::format("{}x{}", kWidth, kHeight);
    const fs::path shot = m_dir / "tessera-view.png";
    const RunResult r = runCommand(fmt::format(
        "xvfb-run -a -s {} {}", shellQuote("-screen 0 1280x800x24"),
        commandLine(fs::path(TESSERA_BIN_DIR) / "tessera-view",
                    {scene().package.string(), "--screenshot", shot.string(), "--size", size, "--validation"})));
    expectClean(r);
    const Png png = readPng(shot);
    ASSERT_EQ(png.width, kWidth);
    ASSERT_EQ(png.height, kHeight);
    // The window starts at the first view of the default walkthrough: the headless run's
    // first frame at the same size is the same camera.
    const RunResult headless = view({"--headless", "--out", (m_dir / "walk").string(), "--size", size, "--fps", "0.01"});
    expectClean(headless);
    const Png reference = readPng(m_dir / "walk" / "frame_0000.png");
    ASSERT_EQ(reference.width, kWidth);
    double sceneDiff = 0, panelDiff = 0;
    int sceneCount = 0, panelCount = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            double d = 0;
            for (int c = 0; c < 3; ++c) d += std::abs(int(png.at(x, y)[c]) - int(reference.at(x, y)[c]));
            if (x >= kWidth - 150) {
                sceneDiff += d / 3;
                ++sceneCount;
            } else if (x >= 20 && x < 200 && y >= 20 && y < 200) {
                panelDiff += d / 3;
                ++panelCount;
            }
        }
    sceneDiff /= sceneCount;
    panelDiff /= panelCount;
    std::cout << "mean |screenshot - headless|: beside the panel " << sceneDiff << ", in the panel " << panelDiff << "\n";
    EXPECT_LT(sceneDiff, 3.0) << "the window does not show the rendered scene";
    EXPECT_GT(panelDiff, 20.0) << "the panel is not drawn over the scene";
    EXPECT_GT(spread(png), 5.0);

    const fs::path artifacts = fs::path(TESSERA_TEST_OUTPUT_DIR) / "screenshots";
    fs::create_directories(artifacts);
    fs::copy_file(shot, artifacts / "tessera-view.png", fs::copy_options::overwrite_existing);
    std::cout << "screenshot: " << (artifacts / "tessera-view.png").string() << "\n";
}

}  // namespace
}  // namespace tessera::app::test
