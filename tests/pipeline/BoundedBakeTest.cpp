// The bake works through its views one at a time in bounded memory (Bake.h); its package
// must be, byte for byte, what the stage-by-stage pipeline writes: every stage over every
// view, all of them in memory, then one package (referenceBake below, the reference the
// bounded bake is held to). Whatever the memory budget (down to one byte: every view dropped
// as soon as it may be, and computed again when needed) and the thread count.
//
// Under the sanitizers (support/SanitizerRun.h) the matrix is reduced to the cases that take
// distinct paths through the bake: a one-byte budget with 2 threads (views dropped and
// recomputed while others are computed in parallel) and a budget of four views (dropped by
// the budget, not at once), which must give the same bytes; the default budget is the
// synthetic bake of test_bake, and the stage-by-stage reference calls the same stages the
// bake does, so it is not baked there. The Release suite runs every case against the
// reference.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "PipelineTestUtil.h"
#include "bake/Bake.h"
#include "bake/Exposure.h"
#include "package/Pack.h"
#include "support/SanitizerRun.h"
#include "tessera/core/FileIO.h"

namespace fs = std::filesystem;
using namespace tessera;
using namespace tessera::baker;

namespace {

// The stage-by-stage pipeline: each stage over all views, then the package.
void referenceBake(const fs::path& capturePath, const fs::path& out, const BakeOptions& options) {
    ImportOptions import = options.import;
    import.minImageSide = std::max(import.minImageSide, options.superpixels.regionSize);
    auto capture = importCapture(capturePath, import);
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    auto exposure = estimateExposure(*capture);
    ASSERT_TRUE(exposure.ok()) << exposure.error().message;
    capture->exposure = *exposure;
    const size_t n = capture->views.size();
    std::vector<SuperpixelResult> superpixels(n);
    std::vector<DepthSampleResult> samples(n);
    std::vector<DepthSynthesisResult> synthetic(n);
    std::vector<ViewGeometry> geometry(n);
    for (size_t v = 0; v < n; ++v) {
        const InputView& view = capture->views[v];
        superpixels[v] = *computeSuperpixels(view.image, options.superpixels);
        samples[v] = *computeDepthSamples(superpixels[v], view.camera, view.observations, options.depthSamples);
        synthetic[v] = *synthesiseDepth(superpixels[v], samples[v], options.synthesis);
        geometry[v] = *buildGeometry(view.camera, superpixels[v], samples[v], synthetic[v], options.geometry);
    }
    std::vector<SelectionInput> selectionInputs;
    for (size_t v = 0; v < n; ++v)
        selectionInputs.push_back({&capture->views[v], nullptr, &superpixels[v], &geometry[v]});
    auto selection = selectLabels(selectionInputs, options.selection);
    ASSERT_TRUE(selection.ok()) << selection.error().message;
    std::vector<PackInput> packInputs;
    for (size_t v = 0; v < n; ++v)
        packInputs.push_back({&capture->views[v], nullptr, &superpixels[v], &geometry[v], &(*selection)[v]});
    auto written = writePackage(out, *capture, packInputs, options.toJson());
    ASSERT_TRUE(written.ok()) << written.error().message;
}

// 10 views of the synthetic street at 160x107, each scored against its 2 nearest: a
// decision reads 3 views of 10, so a small budget really drops and recomputes views.
const fs::path& streetCapture() {
    static const fs::path dir = [] {
        auto capture = tessera::test::synthTestCapture(
            {.views = 10, .testViews = 1, .width = 160, .height = 107, .samples = 1, .seed = 1},
            tessera::test::processFolder("pipeline", "bounded"));
        if (!capture) throw std::runtime_error(capture.error().message);
        return *capture;
    }();
    return dir;
}

BakeOptions smallOptions() {
    BakeOptions options;
    options.superpixels.regionSize = 12;
    options.selection.neighbours = 2;
    return options;
}

std::vector<std::byte> bytesOf(const fs::path& path) {
    auto bytes = readFile(path);
    EXPECT_TRUE(bytes.ok()) << path;
    return bytes.ok() ? *bytes : std::vector<std::byte>{};
}

}  // namespace

TEST(BoundedBake, ByteIdenticalToTheStageByStagePipelineWhateverTheBudget) {
    const fs::path dir = pipeline_test::scratch("bounded-out");
    const BakeOptions options = smallOptions();
    const bool sanitizers = tessera::test::sanitizerRun();
    // Under the sanitizers the first bounded bake's bytes are the reference the four-view
    // bake must match.
    std::vector<std::byte> expected;
    if (!sanitizers) {
        referenceBake(streetCapture(), dir / "reference.tpk", options);
        expected = bytesOf(dir / "reference.tpk");
        ASSERT_FALSE(expected.empty());
    }

    struct Case {
        uint64_t budget;
        int threads;
    };
    std::vector<Case> cases{{0, 2}, {1, 1}, {1, 2}, {0, 1}};
    if (sanitizers) {
        cases = {{1, 2}};
        std::cout << "under the sanitizers: budgets 1 (2 threads) and four views, compared with each other;"
                     " the Release suite runs all against the stage-by-stage reference\n";
    }
    uint64_t largest = 0;
    for (const Case c : cases) {
        tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(c.threads));
        BakeRun run;
        run.memoryBudget = c.budget;
        const fs::path out = dir / ("budget-" + std::to_string(c.budget) + "-t" + std::to_string(c.threads) + ".tpk");
        auto report = bakeCapture(streetCapture(), out, options, run);
        ASSERT_TRUE(report.ok()) << report.error().message;
        if (expected.empty()) {
            expected = bytesOf(out);
            ASSERT_FALSE(expected.empty());
        }
        EXPECT_TRUE(bytesOf(out) == expected) << "budget " << c.budget << ", " << c.threads << " threads";
        EXPECT_EQ(report->views, 10u);
        if (c.budget == 1) {
            // Every view dropped as soon as the next decision does not read it (and computed
            // again if a later one does): never more than one decision's views (3) resident,
            // plus the encoded views waiting for the package.
            EXPECT_GE(report->computations, 10u);
            EXPECT_LE(report->peakResidentBytes, 3 * report->largestViewBytes + (1u << 20));
            if (largest == 0) largest = report->largestViewBytes;  // when no unbounded case runs
        } else {
            EXPECT_EQ(report->recomputed, 0u);
            EXPECT_EQ(report->computations, 10u);
            largest = report->largestViewBytes;
        }
    }
    // A budget of a few views: what is resident stays within it (plus the encoded views
    // waiting for the package, bounded here by the budget too).
    ASSERT_GT(largest, 0u);
    BakeRun run;
    run.memoryBudget = 4 * largest;
    auto report = bakeCapture(streetCapture(), dir / "four.tpk", options, run);
    ASSERT_TRUE(report.ok()) << report.error().message;
    EXPECT_TRUE(bytesOf(dir / "four.tpk") == expected);
    EXPECT_LE(report->peakResidentBytes, run.memoryBudget + largest);
}

// The street with its photos' names in the reverse order of the walk: the views are decided
// along the walk, so each waits for those after it on the walk, which come before it in the
// package. Kept in memory or all of them in the temporary file, the package is the same.
TEST(BoundedBake, ViewsWaitingForThePackageGoToDiskWithTheSameBytes) {
    const fs::path capture = pipeline_test::scratch("reversed-names") / "capture";
    fs::copy(streetCapture(), capture, fs::copy_options::recursive);
    fs::remove_all(capture / "gt" / "classes");  // named by the views' old names; not needed here
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(capture / "images")) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    auto images = readTextFile(capture / "sparse" / "images.txt");
    ASSERT_TRUE(images.ok());
    std::string text = *images;
    for (size_t i = 0; i < names.size(); ++i) {
        const std::string reversed = "r" + names[names.size() - 1 - i];
        for (size_t at = text.find(" " + names[i] + "\n"); at != std::string::npos; at = text.find(" " + names[i] + "\n"))
            text.replace(at + 1, names[i].size(), reversed);
        fs::rename(capture / "images" / names[i], capture / "images" / reversed);
    }
    ASSERT_TRUE(writeTextFileAtomic(capture / "sparse" / "images.txt", text).ok());

    const BakeOptions options = smallOptions();
    const fs::path dir = capture.parent_path();
    auto inMemory = bakeCapture(capture, dir / "memory.tpk", options, BakeRun{});
    ASSERT_TRUE(inMemory.ok()) << inMemory.error().message;
    EXPECT_EQ(inMemory->spilledBytes, 0u);
    BakeRun run;
    run.maxPendingBytes = 0;
    auto spilled = bakeCapture(capture, dir / "spilled.tpk", options, run);
    ASSERT_TRUE(spilled.ok()) << spilled.error().message;
    EXPECT_GT(spilled->spilledBytes, 0u);
    EXPECT_TRUE(bytesOf(dir / "spilled.tpk") == bytesOf(dir / "memory.tpk"));
    std::cout << "[ spill ] " << spilled->spilledBytes / 1e6 << " MB of decided views waited on disk\n";
}
