// Scene recipes: the shipped one parses; bad JSON and bad keys give an error naming the file
// (and the key); bad options are rejected before anything is written.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "synth/SceneRecipe.h"
#include "synth/SynthCapture.h"
#include "synth/SynthOutput.h"
#include "tessera/core/FileIO.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

fs::path writeRecipe(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth-recipes";
    fs::create_directories(dir);
    const fs::path path = dir / name;
    EXPECT_TRUE(writeTextFileAtomic(path, text).ok());
    return path;
}

std::string errorOf(const fs::path& recipe) {
    synth::SynthOptions o;
    o.out = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth-recipes" / "out";
    o.scene = recipe.string();
    auto r = synth::runSynth(o);
    return r.ok() ? std::string() : r.error().message;
}

}  // namespace

TEST(SynthRecipe, ShippedStreetRecipeParses) {
    auto recipe = synth::loadSceneRecipe(synth::sceneRecipePath("street"));
    ASSERT_TRUE(recipe.ok()) << recipe.error().message;
    EXPECT_EQ(recipe->name, "street");
    EXPECT_FALSE(recipe->boxes.empty());
    EXPECT_FALSE(recipe->trees.empty());
    EXPECT_FALSE(recipe->ellipsoids.empty());
}

TEST(SynthRecipe, InvalidJsonNamesTheFile) {
    const fs::path p = writeRecipe("broken.json", "{ \"name\": \"x\", ");
    const std::string e = errorOf(p);
    EXPECT_NE(e.find("broken.json"), std::string::npos) << e;
    EXPECT_NE(e.find("JSON"), std::string::npos) << e;
}

TEST(SynthRecipe, BadKeyNamesTheFileAndTheKey) {
    const fs::path p = writeRecipe(
        "badkey.json",
        R"({"name": "x", "materials": {"m": {"pattern": "brick", "class": "facade", "colour": [1, 1, 1]}},
            "ground": {"material": "m"}, "boxes": [{"min": [0, 0, 0], "max": [1, "a", 1], "material": "m"}]})");
    const std::string e = errorOf(p);
    EXPECT_NE(e.find("badkey.json"), std::string::npos) << e;
    EXPECT_NE(e.find("boxes[0].max"), std::string::npos) << e;
}

TEST(SynthRecipe, UnknownMaterialIsNamed) {
    const fs::path p = writeRecipe(
        "badmaterial.json",
        R"({"name": "x", "materials": {"m": {"pattern": "brick", "class": "facade", "colour": [1, 1, 1]}},
            "ground": {"material": "nope"}})");
    const std::string e = errorOf(p);
    EXPECT_NE(e.find("badmaterial.json"), std::string::npos) << e;
    EXPECT_NE(e.find("ground.material"), std::string::npos) << e;
    EXPECT_NE(e.find("nope"), std::string::npos) << e;
}

TEST(SynthRecipe, MissingRecipeFileIsNamed) {
    const std::string e =
        errorOf(fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth-recipes" / "absent.json");
    EXPECT_NE(e.find("absent.json"), std::string::npos) << e;
}

TEST(SynthRecipe, RefusesToOverwriteAForeignFolder) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth-recipes" / "foreign";
    fs::remove_all(dir);
    fs::create_directories(dir);
    ASSERT_TRUE(writeTextFileAtomic(dir / "precious.txt", "keep me").ok());
    synth::SynthOptions o;
    o.out = dir;
    o.width = 32;
    o.height = 32;
    auto r = synth::runSynth(o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("foreign"), std::string::npos) << r.error().message;
    EXPECT_TRUE(fs::exists(dir / "precious.txt"));
}

TEST(SynthRecipe, BadOptionsAreRejected) {
    synth::SynthOptions o;
    o.out = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth-recipes" / "never";
    o.views = 1;
    EXPECT_FALSE(synth::runSynth(o).ok());
    o.views = 4;
    o.width = 0;
    EXPECT_FALSE(synth::runSynth(o).ok());
    o.width = 64;
    o.samples = 0;
    EXPECT_FALSE(synth::runSynth(o).ok());
    EXPECT_FALSE(fs::exists(o.out));
}


TEST(SynthOutput, DepthTiffKeepsEveryFloatExactly) {
    synth::ViewRender r;
    r.width = 37;
    r.height = 21;
    r.depth.resize(static_cast<size_t>(r.width * r.height));
    for (size_t i = 0; i < r.depth.size(); ++i)
        r.depth[i] =
            i % 7 == 0 ? 0.0f
                       : 0.1f + static_cast<float>(i) * 0.0137f + 1e-5f * static_cast<float>(i % 3);
    const fs::path path = fs::path(TESSERA_TEST_OUTPUT_DIR) / "synth-recipes" / "depth.tiff";
    fs::create_directories(path.parent_path());
    ASSERT_TRUE(synth::writeDepthTiff(path, r).ok());
    const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), CV_32FC1);
    ASSERT_EQ(back.cols, r.width);
    ASSERT_EQ(back.rows, r.height);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            ASSERT_EQ(back.at<float>(y, x), r.depth[static_cast<size_t>(y * r.width + x)])
                << x << "," << y;
}
