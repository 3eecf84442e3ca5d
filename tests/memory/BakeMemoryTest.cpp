// The promise of bounded memory, guarded: the bake of N and of 4N views of the long street
// (of one capture of 4N views, the N evenly spaced along the whole street with --max-views,
// so that both bakes cut views of the same kind), at the default point density, by the real
// program; its peak resident memory may not grow by more than 1.3x. A feature that holds an
// array over the whole capture (every view's tracks, every point's views) grows with the
// views and fails here. The capture is made by `synth`, which streams too (its peak is
// printed; docs/scale.md measures it).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/MeasuredRun.h"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

// Small photos at the default point density: the synthetic SfM points are sampled on a grid
// whose spacing scales with the width, so every view has as many observations as a full-size
// one (down to 180 pixels wide), while the photos are quick to render and cut. A decision
// scores against its `kNeighbours` nearest views, so the view data resident at once does not
// grow with the views; larger superpixels and no MESH keep the bake quick, and change
// nothing of what it holds per view or per point.
constexpr int kViews = 16;
constexpr const char* kSize = "180x120";
const std::vector<std::string> kBakeOptions = {"--neighbours", "4", "--superpixel-size", "40", "--no-mesh"};

const std::string kProgram = TESSERA_BIN_DIR "/tessera-bake";

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "bake-memory" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

MeasuredRun synth(const fs::path& dir, int views) {
    const MeasuredRun run = runMeasured({kProgram, "synth", "--scene", "long-street", "--views", std::to_string(views),
                                         "--size", kSize, "--test-views", "0", "--samples", "1", "--out",
                                         (dir / "capture").string()},
                                        dir / "synth.log");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_LT(run.callerRssBytes, run.peakRssBytes / 4) << "the caller is too large to measure its child";
    std::printf("[ memory ] synth of %d views: peak %.1f MB\n", views, run.peakRssBytes / 1e6);
    return run;
}

// Bakes `views` views of the capture (0: all of them).
MeasuredRun bake(const fs::path& capture, const fs::path& dir, int views) {
    std::vector<std::string> argv = {kProgram, "bake", capture.string(), "--out", (dir / "scene.tpk").string(),
                                     "--max-views", std::to_string(views)};
    argv.insert(argv.end(), kBakeOptions.begin(), kBakeOptions.end());
    const MeasuredRun run = runMeasured(argv, dir / "bake.log");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_LT(run.callerRssBytes, run.peakRssBytes / 4) << "the caller is too large to measure its child";
    std::printf("[ memory ] bake of %s views: peak %.1f MB\n", views ? std::to_string(views).c_str() : "all",
                run.peakRssBytes / 1e6);
    return run;
}

TEST(BakeMemory, PeakStaysFlatFromNToFourTimesNViewsOfTheLongStreet) {
    const fs::path smallDir = scratch("small"), largeDir = scratch("large");
    synth(largeDir, 4 * kViews);
    const uint64_t small = bake(largeDir / "capture", smallDir, kViews).peakRssBytes;
    const uint64_t large = bake(largeDir / "capture", largeDir, 0).peakRssBytes;
    ASSERT_GT(small, 0u);
    EXPECT_LT(double(large) / double(small), 1.3)
        << "bake peak " << small / 1e6 << " MB at " << kViews << " views, " << large / 1e6 << " MB at " << 4 * kViews;
}

}  // namespace
}  // namespace tessera::test
