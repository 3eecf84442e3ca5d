// Every real capture in ../shared/datasets bakes without error (downscaled and with a few
// views, to stay fast; the full-size bakes are benchmark runs). The four share one layout
// (JPEG photos, one PINHOLE camera, a COLMAP text model), so under the sanitizers
// (support/SanitizerRun.h) one of them takes that path through the import and the bake;
// the Release suite bakes all four.
#include <gtest/gtest.h>

#include "PipelineTestUtil.h"
#include "bake/Bake.h"
#include "support/SanitizerRun.h"
#include "tessera/core/Progress.h"
#include "tessera/format/PackageReader.h"

using namespace tessera;
using namespace tessera::baker;
namespace fs = std::filesystem;

class DatasetBake : public ::testing::TestWithParam<const char*> {};

TEST_P(DatasetBake, BakesWithoutError) {
    const fs::path capture = fs::path(TESSERA_SHARED_DIR) / "datasets" / GetParam();
    if (!fs::is_directory(capture)) GTEST_SKIP() << capture << " is absent (no ../shared here)";
    if (tessera::test::sanitizerRun() && std::string(GetParam()) != "lundstreet")
        GTEST_SKIP() << "under the sanitizers: lundstreet only; the Release suite bakes every capture";
    Progress::setQuiet(true);
    BakeOptions options;
    options.import.maxSize = 480;
    options.import.maxViews = 5;
    const fs::path out = pipeline_test::scratch(std::string("dataset-") + GetParam()) / "scene.tpk";
    auto report = bakeCapture(capture, out, options);
    ASSERT_TRUE(report.ok()) << report.error().message;
    auto reader = format::PackageReader::open(out);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    EXPECT_EQ(reader->viewCount(), 5u);
    uint64_t all = 0, planar = 0;
    for (const auto& c : report->labelCounts) {
        all += c[0] + c[1] + c[2];
        planar += c[0] + c[1];
    }
    EXPECT_GT(all, 500u);
    std::cout << GetParam() << ":\n" << formatLabelTable(report->labelCounts);
    // Most superpixels of these urban scenes are drawn as planes.
    EXPECT_GT(static_cast<double>(planar) / all, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Shared, DatasetBake,
                         ::testing::Values("herzjesu25", "castle30", "sceaux", "lundstreet"));
