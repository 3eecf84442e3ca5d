// The per-view exposure the bake estimates from the tracks (pipeline/Exposure.h).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <random>

#include "PipelineTestUtil.h"
#include "import/CaptureImport.h"
#include "bake/Exposure.h"
#include "tessera/core/Progress.h"

namespace tessera::baker {
namespace {

namespace fs = std::filesystem;

// Tracks of surface colours seen by random subsets of `gains.size()` views, each view's
// colour its gain times the surface's (a fifth of the observations replaced by colours
// unrelated to the surface: occlusions, highlights, wrong matches).
std::vector<std::vector<TrackColour>> syntheticTracks(const std::vector<Exposure>& gains, int tracks,
                                                      double outliers, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> albedo(20.0f, 180.0f), unit(0.0f, 1.0f);
    std::vector<std::vector<TrackColour>> out(gains.size());
    for (int t = 0; t < tracks; ++t) {
        const std::array<float, 3> surface{albedo(rng), albedo(rng), albedo(rng)};
        for (size_t v = 0; v < gains.size(); ++v) {
            if (unit(rng) < 0.4f) continue;  // not seen from there
            TrackColour c{uint64_t(1000 + t), {}};
            const bool wrong = unit(rng) < outliers;
            for (int ch = 0; ch < 3; ++ch) c.rgb[ch] = wrong ? 10.0f + 230.0f * unit(rng) : surface[ch] * gains[v][ch];
            out[v].push_back(c);
        }
    }
    return out;
}

TEST(Exposure, RecoversEachViewsGainDespiteOutliers) {
    const std::vector<Exposure> truth = {{1.0f, 1.0f, 1.0f},    {1.25f, 1.2f, 1.3f}, {0.8f, 0.85f, 0.9f},
                                         {1.0f, 1.05f, 0.95f}, {0.7f, 0.7f, 0.7f},  {1.1f, 1.0f, 1.0f},
                                         {1.0f, 1.0f, 1.0f}};
    const auto tracks = syntheticTracks(truth, 800, 0.2, 7);
    const auto gains = solveExposure(tracks);
    ASSERT_EQ(gains.size(), truth.size());
    // The gauge is the median view: compare ratios to view 0 (gain 1 in the truth).
    for (size_t v = 0; v < truth.size(); ++v)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(gains[v][c] / gains[0][c], truth[v][c], 0.02f * truth[v][c]) << "view " << v << " channel " << c;
    // The median view's exposure is 1 per channel.
    for (int c = 0; c < 3; ++c) {
        std::vector<float> all;
        for (const auto& g : gains) all.push_back(g[c]);
        std::nth_element(all.begin(), all.begin() + 3, all.end());
        EXPECT_FLOAT_EQ(all[3], 1.0f);
    }
    // The same input, the same output.
    EXPECT_EQ(solveExposure(tracks), gains);
}

TEST(Exposure, AViewWithTooFewSharedTracksKeepsOne) {
    std::vector<Exposure> truth(5, Exposure{1.0f, 1.0f, 1.0f});
    truth[4] = {1.5f, 1.5f, 1.5f};
    auto tracks = syntheticTracks(truth, 400, 0.0, 3);
    tracks[4].resize(10);  // 10 observations: fewer than ExposureOptions::minTracks
    const auto gains = solveExposure(tracks);
    EXPECT_EQ(gains[4], (Exposure{1.0f, 1.0f, 1.0f}));
    // No tracks at all: every view 1, nothing divided by zero.
    const auto none = solveExposure(std::vector<std::vector<TrackColour>>(3));
    for (const auto& g : none) EXPECT_EQ(g, (Exposure{1.0f, 1.0f, 1.0f}));
    // A view further from the others than ExposureOptions::maxRatio is clamped to it.
    truth[4] = {3.0f, 3.0f, 3.0f};
    const auto bright = syntheticTracks(truth, 400, 0.0, 5);
    EXPECT_NEAR(solveExposure(bright)[4][0], 3.0f, 0.03f);
    ExposureOptions o;
    o.maxRatio = 2.0f;
    const auto clamped = solveExposure(bright, o);
    for (float g : clamped[4]) EXPECT_FLOAT_EQ(g, 2.0f);
}

// Over its budget the estimate keeps the tracks of a hash-chosen share of the points, the
// same share whatever order the views come in, and still finds every view's gain.
TEST(Exposure, ThinsTheTracksToItsBudgetTheSameWhateverTheOrder) {
    const std::vector<Exposure> truth = {{1.0f, 1.0f, 1.0f},  {1.25f, 1.2f, 1.3f}, {0.8f, 0.85f, 0.9f},
                                         {1.0f, 1.05f, 0.95f}, {0.7f, 0.7f, 0.7f},  {1.1f, 1.0f, 1.0f}};
    const auto tracks = syntheticTracks(truth, 6000, 0.2, 11);
    size_t all = 0;
    for (const auto& t : tracks) all += t.size();
    ExposureOptions options;
    options.maxSamples = all / 5;
    ExposureSamples forward(options.maxSamples), backward(options.maxSamples);
    for (uint32_t v = 0; v < tracks.size(); ++v) forward.add(v, tracks[v]);
    for (uint32_t v = uint32_t(tracks.size()); v-- > 0;) backward.add(v, tracks[v]);
    EXPECT_EQ(forward.level(), 3);  // a fifth of the colours fit: one point in eight is kept
    EXPECT_EQ(backward.level(), forward.level());
    EXPECT_LE(forward.size(), options.maxSamples);
    EXPECT_GT(forward.size(), all / 16);
    EXPECT_EQ(backward.size(), forward.size());
    const auto thinned = std::move(forward).solve(tracks.size(), options);
    EXPECT_EQ(std::move(backward).solve(tracks.size(), options), thinned);
    EXPECT_EQ(solveExposure(tracks, options), thinned);
    for (size_t v = 0; v < truth.size(); ++v)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(thinned[v][c] / thinned[0][c], truth[v][c], 0.03f * truth[v][c]) << "view " << v;
    // Within its budget nothing is thinned: the estimate of every track.
    ExposureSamples everything(all);
    for (uint32_t v = 0; v < tracks.size(); ++v) everything.add(v, tracks[v]);
    EXPECT_EQ(everything.level(), 0);
    EXPECT_EQ(everything.size(), all);
    ExposureOptions unbounded;
    unbounded.maxSamples = all;
    EXPECT_EQ(std::move(everything).solve(tracks.size()), solveExposure(tracks, unbounded));
}

TEST(Exposure, SamplesTrackColoursAwayFromEdgesAndClipping) {
    cv::Mat bgr(40, 60, CV_8UC3, cv::Scalar(30, 60, 90));  // B, G, R
    bgr(cv::Rect(40, 0, 20, 40)).setTo(cv::Scalar(255, 255, 255));
    std::vector<PointObservation> obs;
    auto at = [&](double x, double y, uint64_t id, uint32_t views = 0) {
        PointObservation o;
        o.pointId = id;
        o.pixel = {x, y};
        o.views = views;
        obs.push_back(o);
    };
    at(10.5, 10.5, 1);     // inside, plain
    at(1.5, 10.5, 2);      // its 5x5 box leaves the photo
    at(50.5, 20.5, 3);     // saturated
    at(20.5, 20.5, 4, 3);  // a dense point (seen by 3 views): not a track
    at(std::nan(""), 5, 5);
    const auto colours = sampleTrackColours(bgr, obs);
    ASSERT_EQ(colours.size(), 1u);
    EXPECT_EQ(colours[0].pointId, 1u);
    EXPECT_FLOAT_EQ(colours[0].rgb[0], 90.0f);  // R first
    EXPECT_FLOAT_EQ(colours[0].rgb[1], 60.0f);
    EXPECT_FLOAT_EQ(colours[0].rgb[2], 30.0f);
}

// End to end on the synthetic street: one photo made 25 % brighter is found so, the others
// stay at 1 (the street is rendered under one light, with one exposure).
TEST(Exposure, FindsTheBrightenedPhotoOfACapture) {
    Progress::setQuiet(true);
    const fs::path dir = pipeline_test::scratch("exposure") / "capture";
    fs::copy(pipeline_test::smallSyntheticCapture(), dir, fs::copy_options::recursive);
    const fs::path photo = dir / "images" / "view_003.png";
    cv::Mat image = cv::imread(photo.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty());
    image.convertTo(image, -1, 1.25);
    ASSERT_TRUE(cv::imwrite(photo.string(), image));
    ImportOptions options;
    options.holdout = "none";
    options.loadImages = false;  // as the bake: each photo is read when it is needed
    auto capture = importCapture(dir, options);
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    auto gains = estimateExposure(*capture);
    ASSERT_TRUE(gains.ok()) << gains.error().message;
    ASSERT_EQ(gains->size(), capture->views.size());
    for (size_t v = 0; v < gains->size(); ++v)
        for (int c = 0; c < 3; ++c) {
            const bool brightened = capture->views[v].name == "view_003.png";
            std::printf("[ exposure ] %s %c %.3f\n", capture->views[v].name.c_str(), "RGB"[c], (*gains)[v][c]);
            EXPECT_NEAR((*gains)[v][c], brightened ? 1.25f : 1.0f, 0.03f) << capture->views[v].name;
        }
    // A truncated photo is an error that names it.
    fs::resize_file(photo, 100);
    auto broken = estimateExposure(*capture);
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().message.find("view_003.png"), std::string::npos) << broken.error().message;
}

}  // namespace
}  // namespace tessera::baker
