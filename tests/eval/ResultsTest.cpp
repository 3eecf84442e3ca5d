// --eval's and --bench's results: the JSON's exact keys and values, means and medians,
// non-finite numbers as null, the text tables and the report's HTML.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "tessera/eval/BenchResults.h"
#include "tessera/eval/EvalResults.h"
#include "tessera/eval/HtmlReport.h"

namespace tessera::eval {
namespace {

std::set<std::string> keysOf(const nlohmann::ordered_json& j) {
    std::set<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.insert(k);
    return keys;
}

EvalResults sampleEval() {
    EvalResults r;
    r.modes = {"selective", "fplan", "plan", "swarp"};
    r.device = "llvmpipe (LLVM 15.0.6, 256 bits)";
    r.width = 320;
    r.height = 224;
    r.views.push_back({"test_000.png",
                       {21, 20, 22, 19},
                       {0.7, 0.6, 0.75, 0.5},
                       {0.01, 0.02, 0.03, 0.04},
                       {5, 4, 6, 9}});
    r.views.push_back({"test_<1>.png",
                       {23, 22, 24, 21},
                       {0.8, 0.7, 0.85, 0.6},
                       {0.0, 0.01, 0.02, 0.03},
                       {7, 2, 8, 11}});
    r.views.push_back({"test_002.png",
                       {22, 21, 23, 20},
                       {0.9, 0.8, 0.95, 0.7},
                       {0.0, 0.0, 0.0, 0.0},
                       {6, 3, 7, 10}});
    return r;
}

TEST(EvalResults, JsonHasExactlyTheIssuesKeys) {
    const nlohmann::ordered_json j = evalJson(sampleEval());
    EXPECT_EQ(keysOf(j), (std::set<std::string>{"views", "mean", "frame_ms", "device", "size"}));
    ASSERT_EQ(j["views"].size(), 3u);
    for (const auto& v : j["views"]) {
        EXPECT_EQ(keysOf(v), (std::set<std::string>{"name", "psnr", "ssim", "coverage", "holes"}));
        for (const char* metric : {"psnr", "ssim", "coverage", "holes"})
            EXPECT_EQ(keysOf(v[metric]),
                      (std::set<std::string>{"selective", "fplan", "plan", "swarp"}))
                << metric;
    }
    EXPECT_EQ(keysOf(j["mean"]), (std::set<std::string>{"psnr", "ssim"}));
    EXPECT_EQ(j["views"][1]["name"], "test_<1>.png");
    EXPECT_DOUBLE_EQ(j["views"][0]["psnr"]["plan"].get<double>(), 22);
    // "holes" is the filled fraction as measured, "coverage" the covered rest.
    EXPECT_DOUBLE_EQ(j["views"][0]["holes"]["swarp"].get<double>(), 0.04);
    EXPECT_DOUBLE_EQ(j["views"][0]["coverage"]["swarp"].get<double>(), 0.96);
    EXPECT_DOUBLE_EQ(j["views"][2]["coverage"]["fplan"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["mean"]["psnr"]["selective"].get<double>(), 22);
    EXPECT_NEAR(j["mean"]["ssim"]["plan"].get<double>(), 0.85, 1e-12);
    EXPECT_DOUBLE_EQ(j["frame_ms"]["selective"].get<double>(), 6);  // median of 5, 7, 6
    EXPECT_DOUBLE_EQ(j["frame_ms"]["swarp"].get<double>(), 10);
    EXPECT_EQ(j["device"], "llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_EQ(j["size"], nlohmann::ordered_json({320, 224}));
    // Modes keep their rendering order.
    EXPECT_EQ(j["frame_ms"].begin().key(), "selective");
}

TEST(EvalResults, NonFiniteNumbersAreNull) {
    EvalResults r = sampleEval();
    r.views[0].psnr[1] = std::numeric_limits<double>::infinity();
    const nlohmann::ordered_json j = evalJson(r);
    EXPECT_TRUE(j["views"][0]["psnr"]["fplan"].is_null());
    EXPECT_TRUE(j["mean"]["psnr"]["fplan"].is_null());
    EXPECT_FALSE(j["mean"]["psnr"]["plan"].is_null());
    // And it stays valid JSON text.
    const nlohmann::json parsed = nlohmann::json::parse(j.dump());
    EXPECT_TRUE(parsed["views"][0]["psnr"]["fplan"].is_null());
}

TEST(EvalResults, BestModeAndTable) {
    const EvalResults r = sampleEval();
    EXPECT_EQ(r.modes[static_cast<size_t>(r.bestMode("selective"))], "plan");
    EXPECT_EQ(r.modes[static_cast<size_t>(r.bestMode())], "plan");
    const std::string table = evalTable(r);
    EXPECT_NE(table.find("mean"), std::string::npos) << table;
    EXPECT_NE(table.find("selective 22.00 dB, best other mode plan 23.00 dB: -1.00 dB"),
              std::string::npos)
        << table;
    EXPECT_NE(table.find("test_000.png"), std::string::npos) << table;
}

TEST(EvalResults, HtmlShowsNumbersAndImagesEscaped) {
    const EvalResults r = sampleEval();
    const std::string html =
        evalHtml(r, "street & co.tpk", {"psnr.png", {"a.png", "b.png", "c.png"}, "eval.json"});
    EXPECT_NE(html.find("street &amp; co.tpk"), std::string::npos);
    EXPECT_NE(html.find("test_&lt;1&gt;.png"), std::string::npos);
    EXPECT_EQ(html.find("test_<1>"), std::string::npos);
    for (const char* file : {"psnr.png", "a.png", "b.png", "c.png", "eval.json"})
        EXPECT_NE(html.find(fmt::format("\"{}\"", file)), std::string::npos) << file;
    EXPECT_NE(html.find("<td>22.00</td>"), std::string::npos);
    EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(BenchResults, JsonMediansP90AndSpeedup) {
    BenchResults r;
    r.modes = {"selective", "fplan", "plan", "swarp"};
    r.frameMs = {{10, 12, 11, 30}, {8, 9, 8, 8}, {10, 10, 10, 10}, {20, 24, 22, 22}};
    r.hostMs = {{0.5, 0.7, 0.6, 0.9}, {0.4, 0.4, 0.4, 0.4}, {0.4, 0.5, 0.4, 0.5}, {3, 3, 4, 2}};
    r.passes.resize(4);
    r.passes[0].gpuTotal = {5, 6, 7};
    r.device = "GPU";
    r.width = 1280;
    r.height = 720;
    r.frames = 4;
    const nlohmann::ordered_json j = benchJson(r);
    for (const char* key : {"median_ms", "p90_ms", "speedup_vs_swarp", "device", "size", "frames"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_DOUBLE_EQ(j["median_ms"]["selective"].get<double>(), 11.5);
    EXPECT_DOUBLE_EQ(j["median_ms"]["swarp"].get<double>(), 22);
    EXPECT_NEAR(j["p90_ms"]["selective"].get<double>(), 24.6, 1e-9);  // 12 + 0.7 * (30 - 12)
    EXPECT_NEAR(j["speedup_vs_swarp"].get<double>(), 22 / 11.5, 1e-12);
    EXPECT_NEAR(j["speedup_vs_fplan"].get<double>(), 8 / 11.5, 1e-12);
    EXPECT_DOUBLE_EQ(j["pass_ms"]["selective"]["gpu_total"].get<double>(), 6);
    EXPECT_DOUBLE_EQ(j["host_ms"]["selective"].get<double>(), 0.65);
    EXPECT_DOUBLE_EQ(j["host_ms"]["swarp"].get<double>(), 3);
    EXPECT_EQ(j["size"], nlohmann::ordered_json({1280, 720}));
    EXPECT_EQ(j["frames"], 4);
    const std::string table = benchTable(r);
    EXPECT_NE(table.find("\nselective "), std::string::npos) << table;
    EXPECT_NE(table.find("speed-up 1.91x"), std::string::npos) << table;
    // No fragment counts: no key, no table.
    EXPECT_FALSE(j.contains("fragments_per_pixel"));
    EXPECT_EQ(table.find("fragments shaded"), std::string::npos) << table;
}

TEST(BenchResults, FragmentsPerPixelMediansPerMode) {
    BenchResults r;
    r.modes = {"selective", "fplan"};
    r.frameMs = {{10, 11, 12}, {9, 9, 9}};
    r.passes.resize(2);
    r.passes[0].planarFragments = {1.5, 1.7, 1.6};
    r.passes[0].warpFragments = {1.0, 0.8, 0.9};
    r.passes[0].blendFragments = {1.01, 1.01, 1.01};
    const nlohmann::ordered_json j = benchJson(r);
    ASSERT_TRUE(j.contains("fragments_per_pixel"));
    const auto& f = j["fragments_per_pixel"];
    EXPECT_DOUBLE_EQ(f["selective"]["planar"].get<double>(), 1.6);
    EXPECT_DOUBLE_EQ(f["selective"]["warp"].get<double>(), 0.9);
    EXPECT_DOUBLE_EQ(f["selective"]["layer"].get<double>(), 2.5);  // per frame, then the median
    EXPECT_DOUBLE_EQ(f["selective"]["blend"].get<double>(), 1.01);
    EXPECT_FALSE(f.contains("fplan"));  // its counts never came back
    const std::string table = benchTable(r);
    EXPECT_NE(table.find("selective     1.600    0.900    2.500    1.010"), std::string::npos) << table;
}

TEST(BenchResults, MissingModesGiveNull) {
    BenchResults r;
    r.modes = {"fplan"};
    r.frameMs = {{1, 2, 3}};
    EXPECT_TRUE(benchJson(r)["speedup_vs_swarp"].is_null());
    EXPECT_TRUE(benchJson(r)["host_ms"]["fplan"].is_null());  // not measured
}

}  // namespace
}  // namespace tessera::eval
