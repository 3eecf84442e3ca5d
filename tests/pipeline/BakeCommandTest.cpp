// The real `tessera-bake` binary on bad output paths and a capture it cannot bake: one error
// line naming the path, exit status 1 (never a signal), and nothing written.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "PipelineTestUtil.h"
#include "support/RunTool.h"

namespace fs = std::filesystem;

namespace {

using tessera::test::ToolRun;

ToolRun bake(const std::string& arguments) { return tessera::test::runBake(arguments); }

void expectRefused(const ToolRun& run, std::initializer_list<std::string> parts) {
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << run.output;
    for (const std::string& part : parts)
        EXPECT_NE(run.output.find(part), std::string::npos) << "missing '" << part << "' in: " << run.output;
}

}  // namespace

// The output is checked before the capture is even read: a bad --out (an existing folder
// included) fails at once, not at the final rename after the bake.
TEST(BakeCommand, BadOutputPathsFailFirst) {
    const fs::path capture = tessera::pipeline_test::makeTinyCapture("cli-out");
    const fs::path scratch = tessera::pipeline_test::scratch("cli-out-dir");
    const std::string in = capture.string() + " --quiet";

    expectRefused(bake("bake " + in + " --out " + scratch.string()), {"--out", scratch.string(), "folder"});
    EXPECT_TRUE(fs::is_empty(scratch));
    expectRefused(bake("bake " + in + " --out /dev/full"), {"--out", "/dev/full", "not a regular file"});
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
    expectRefused(bake("bake " + in + " --out " + (scratch / "no" / "x.tpk").string()), {"does not exist"});
    // Checked before the capture: a missing capture with a bad output names the output.
    expectRefused(bake("bake /nonexistent/capture --out /dev/full"), {"/dev/full"});
    expectRefused(bake("export-gltf /nonexistent.tpk " + scratch.string()), {scratch.string(), "folder"});
    expectRefused(bake("synth --out /dev/full"), {"/dev/full", "not a folder"});
    expectRefused(bake("densify " + in + " --out " + scratch.string()), {"--out", scratch.string(), "folder"});
    EXPECT_FALSE(fs::exists(capture / "dense"));
}

// Images too small to cut into superpixels are an error naming them, never a crash of the
// superpixel stage.
TEST(BakeCommand, TinyImagesAreAnErrorNotACrash) {
    const fs::path capture = tessera::pipeline_test::makeTinyCapture("cli-tiny");
    auto model = tessera::colmap::readModel(capture / "sparse");
    ASSERT_TRUE(model.ok());
    model->cameras[1].width = model->cameras[1].height = 1;
    model->cameras[1].params = {2, 2, 0.5, 0.5};
    ASSERT_TRUE(tessera::colmap::writeModel(*model, capture / "sparse", tessera::colmap::ModelFormat::Text).ok());
    for (int v = 0; v < 3; ++v)
        cv::imwrite((capture / "images" / ("img" + std::to_string(v) + ".png")).string(),
                    cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)));
    const fs::path out = tessera::pipeline_test::scratch("cli-tiny-out") / "scene.tpk";
    expectRefused(bake("bake " + capture.string() + " --quiet --out " + out.string()),
                  {"img0.png", "too small"});
    EXPECT_TRUE(fs::is_empty(out.parent_path()));
}

// --superpixel-size is auto or a size in pixels; anything else is refused before the bake.
TEST(BakeCommand, SuperpixelSizeIsAutoOrPixels) {
    const fs::path capture = tessera::pipeline_test::makeTinyCapture("cli-spsize");
    const fs::path out = tessera::pipeline_test::scratch("cli-spsize-out") / "scene.tpk";
    const std::string in = "bake " + capture.string() + " --quiet --out " + out.string();
    for (const char* bad : {"1", "0", "12px", "big", "99999"})
        expectRefused(bake(in + " --superpixel-size " + bad), {"--superpixel-size", std::string("'") + bad + "'"});
    EXPECT_TRUE(fs::is_empty(out.parent_path()));
}
