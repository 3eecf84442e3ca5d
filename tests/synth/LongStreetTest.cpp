// The scene that grows with its views (recipe "repeat", assets/scenes/long-street.json): the
// walk stretches with the view count, the geometry follows it, and each view sees as much
// scene -- so observations per view stay flat as views are added (a fixed scene's grow).
#include <gtest/gtest.h>

#include <filesystem>

#include "colmap/ColmapModel.h"
#include "synth/RepeatedScene.h"
#include "synth/SceneRecipe.h"
#include "synth/SynthCapture.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

// Observations per input view, in walk order.
std::vector<size_t> observationsPerView(const fs::path& capture) {
    auto model = colmap::readModel(capture / "sparse");
    EXPECT_TRUE(model.ok()) << model.error().message;
    std::vector<std::pair<std::string, size_t>> views;
    for (const auto& [id, image] : model->images) views.emplace_back(image.name, image.observations.size());
    std::sort(views.begin(), views.end());
    std::vector<size_t> out;
    for (const auto& v : views) out.push_back(v.second);
    return out;
}

double mean(const std::vector<size_t>& v) {
    double sum = 0;
    for (size_t x : v) sum += double(x);
    return sum / double(v.size());
}

}  // namespace

TEST(LongStreet, RecipeExtendsTheStreetAndStretchesWithItsViews) {
    auto recipe = synth::loadSceneRecipe(synth::sceneRecipePath("long-street"));
    ASSERT_TRUE(recipe.ok()) << recipe.error().message;
    EXPECT_EQ(recipe->name, "long-street");
    ASSERT_TRUE(recipe->repeat.has_value());
    auto street = synth::loadSceneRecipe(synth::sceneRecipePath("street"));
    ASSERT_TRUE(street.ok());
    EXPECT_EQ(recipe->boxes.size(), street->boxes.size());  // the base's geometry, inherited
    EXPECT_FALSE(street->repeat.has_value());

    const synth::SceneRecipe long2000 = synth::repeatedForViews(*recipe, 2000);
    const float walk = long2000.camera.pathEnd.x - long2000.camera.pathStart.x;
    EXPECT_NEAR(walk, 1999 * recipe->repeat->viewSpacing, 1e-2);
    const int copies = synth::repeatCopies(*recipe, 2000);
    EXPECT_EQ(long2000.boxes.size(), street->boxes.size() * size_t(copies));
    // The last copy flanks the end of the walk as the original flanks its start.
    float farthest = 0;
    for (const auto& b : long2000.boxes) farthest = std::max(farthest, b.max.x);
    EXPECT_GT(farthest, long2000.camera.pathEnd.x + 5);
    // The facing is unchanged: lookAt moved with the middle of the walk.
    const float midX = 0.5f * (long2000.camera.pathStart.x + long2000.camera.pathEnd.x);
    EXPECT_NEAR(long2000.camera.lookAt.x - midX,
                street->camera.lookAt.x - 0.5f * (street->camera.pathStart.x + street->camera.pathEnd.x), 1e-2);
    // A fixed scene is left as it is.
    EXPECT_EQ(synth::repeatedForViews(*street, 2000).boxes.size(), street->boxes.size());
}

TEST(LongStreet, ObservationsPerViewStayFlatAsViewsAreAdded) {
    Progress::setQuiet(true);
    std::vector<double> perView;
    std::vector<size_t> lastRun;
    for (int views : {48, 96}) {
        synth::SynthOptions o;
        o.out = fs::path(TESSERA_TEST_OUTPUT_DIR) / "long-street" / std::to_string(views);
        fs::remove_all(o.out);
        o.scene = "long-street";
        o.views = views;
        o.testViews = 2;
        o.width = 96;
        o.height = 64;
        o.samples = 1;
        auto summary = synth::runSynth(o);
        ASSERT_TRUE(summary.ok()) << summary.error().message;
        lastRun = observationsPerView(o.out);
        ASSERT_EQ(lastRun.size(), size_t(views));
        perView.push_back(mean(lastRun));
    }
    EXPECT_LT(perView[1] / perView[0], 1.3) << perView[0] << " -> " << perView[1];
    EXPECT_GT(perView[1] / perView[0], 1 / 1.3) << perView[0] << " -> " << perView[1];
    // The far end of the walk sees buildings too (not an empty plain past the first copy).
    const std::vector<size_t> middle(lastRun.begin() + 40, lastRun.begin() + 56);
    const std::vector<size_t> end(lastRun.end() - 16, lastRun.end());
    EXPECT_GT(mean(end), 0.4 * mean(middle));
}

TEST(LongStreet, FixedScenesStayBelowAThousandViews) {
    synth::SynthOptions o;
    o.out = fs::path(TESSERA_TEST_OUTPUT_DIR) / "long-street" / "too-many";
    o.views = 1500;
    auto r = synth::runSynth(o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("long-street"), std::string::npos) << r.error().message;
    EXPECT_FALSE(fs::exists(o.out));
}
