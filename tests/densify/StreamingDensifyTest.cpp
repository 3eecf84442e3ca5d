// The densify streams over its views in bounded memory (ViewStream.h); its points must be,
// byte for byte, what the all-in-memory densify writes: every view's image and depth maps in
// memory at once, every map swept, then filtered, then fused (referenceDensify below, the
// reference the streaming densify is held to). Whatever the memory budget (down to one byte: every map dropped as
// soon as it may be, and computed again when needed), the thread count and the block size;
// and for --fuse of sharded depth maps too.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>

#include "colmap/ColmapModel.h"
#include "densify/DenseCloudWriter.h"
#include "densify/Densify.h"
#include "densify/DensifySchedule.h"
#include "import/CaptureImport.h"
#include "tessera/core/FileIO.h"
#include "DensifyFixture.h"

namespace fs = std::filesystem;
using namespace tessera;
using namespace tessera::densify;

namespace {

// The all-in-memory densify: all images imported, all maps held.
void referenceDensify(const DensifyOptions& options, const fs::path& out) {
    baker::ImportOptions import;
    import.maxSize = options.maxSize;
    import.holdout = options.holdout;
    import.useDense = false;
    auto capture = baker::importCapture(options.capture, import);
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    auto model = colmap::readModel(options.capture / "sparse");
    ASSERT_TRUE(model.ok()) << model.error().message;
    std::map<std::string, uint32_t> visIndexOf;
    std::map<std::string, const colmap::Camera*> cameraOf;
    for (const auto& [id, image] : model->images) {
        visIndexOf[image.name] = static_cast<uint32_t>(visIndexOf.size());
        cameraOf[image.name] = &model->cameras.at(image.cameraId);
    }
    std::vector<StereoView> views(capture->views.size());
    std::vector<ViewPoints> sparse;
    std::vector<ibr::Camera> cameras;
    for (size_t v = 0; v < views.size(); ++v) {
        baker::InputView& in = capture->views[v];
        StereoView& sv = views[v];
        sv.name = in.name;
        sv.visIndex = visIndexOf.at(in.name);
        sv.camera = in.camera;
        sv.colour = in.image;
        cv::Mat grey;
        cv::cvtColor(in.image, grey, cv::COLOR_BGR2GRAY);
        grey.convertTo(sv.grey, CV_32F, 1.0 / 255);
        sv.scaleToOriginal = static_cast<double>(cameraOf.at(in.name)->width) / in.camera.width();
        std::vector<double> depths;
        for (const auto& o : in.observations)
            if (const double d = sv.camera.depthOf(o.world); d > 0) depths.push_back(d);
        if (depths.size() >= 8) {
            std::sort(depths.begin(), depths.end());
            sv.minDepth = depths[depths.size() / 50] * 0.75;
            sv.maxDepth = depths[depths.size() - 1 - depths.size() / 50] * 1.33;
        }
        std::vector<uint64_t> ids;
        for (const auto& o : in.observations) ids.push_back(o.pointId);
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        ViewPoints points;
        for (uint64_t id : ids) points.positions.push_back(model->points.at(id).position);
        points.ids = std::move(ids);
        sparse.push_back(std::move(points));
        cameras.push_back(sv.camera);
    }
    const auto neighbours =
        selectNeighbours(cameras, [&](size_t v) -> Result<ViewPoints> { return sparse[v]; }, options.neighbours);
    ASSERT_TRUE(neighbours.ok()) << neighbours.error().message;
    for (size_t v = 0; v < views.size(); ++v) views[v].neighbours = (*neighbours)[v];
    std::vector<DepthMap> raw(views.size());
    tbb::parallel_for(size_t{0}, views.size(), [&](size_t v) { raw[v] = sweepDepth(views, v, options.sweep); });
    const auto filtered = filterConsistent(views, raw, options.consistency);
    const auto fused = fuseDepthMaps(views, filtered, options.consistency, options.fusion);
    ASSERT_TRUE(writeDenseCloud(out, fused.points).ok());
}

std::vector<std::byte> bytesOf(const fs::path& path) {
    auto bytes = readFile(path);
    EXPECT_TRUE(bytes.ok()) << path;
    return bytes.ok() ? *bytes : std::vector<std::byte>{};
}

// The fixture's capture at 128 px, each view matched against 2 neighbours: fast, and a
// view's fusion reads 3 of the 6 views, so a small budget really drops and recomputes maps.
DensifyOptions smallOptions() {
    DensifyOptions o;
    o.capture = test::densified().capture;
    o.maxSize = 128;
    o.neighbours.count = 2;
    return o;
}

// The reference's points (PLY, .vis) for smallOptions(), made once.
const std::pair<std::vector<std::byte>, std::vector<std::byte>>& referenceBytes() {
    static const auto bytes = [] {
        const fs::path out = test::scratch("streaming-reference") / "points.ply";
        referenceDensify(smallOptions(), out);
        return std::pair{bytesOf(out), bytesOf(fs::path(out) += ".vis")};
    }();
    return bytes;
}

}  // namespace

TEST(DensifySchedule, ReadsAndReadersAreOneRelation) {
    // 0 reads 1, 1 reads 0 and 2, 2 reads nobody, 3 reads 0.
    const DensifySchedule s({{1}, {2, 0}, {}, {0}});
    EXPECT_EQ(s.readsOf(1), (std::vector<size_t>{0, 1, 2}));
    EXPECT_EQ(s.readersOf(0), (std::vector<size_t>{0, 1, 3}));
    EXPECT_EQ(s.readersOf(2), (std::vector<size_t>{1, 2}));
    EXPECT_EQ(s.nextReader(0, 2), 3u);
    EXPECT_EQ(s.nextReader(2, 3), 4u);  // none: views()
    EXPECT_EQ(s.readsOfAll({0, 3}), (std::vector<size_t>{0, 1, 3}));
}

TEST(StreamingDensify, ByteIdenticalToTheAllInMemoryDensifyWhateverTheBudget) {
    const fs::path dir = test::scratch("streaming");
    const auto& [expected, expectedVis] = referenceBytes();
    ASSERT_FALSE(expected.empty());
    struct Case {
        uint64_t budget;  // in views' worth; 0: the default budget (half the RAM), 1000: one byte
        int threads;
        size_t blockViews;
    };
    DensifySummary full;
    for (const Case c : {Case{0, 2, 0}, Case{1000, 1, 0}, Case{4, 2, 2}}) {
        tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(c.threads));
        auto o = smallOptions();
        o.memoryBudget = c.budget == 1000 ? 1 : c.budget * full.largestViewBytes;
        o.blockViews = c.blockViews;
        o.out = dir / ("budget-" + std::to_string(c.budget) + "-t" + std::to_string(c.threads) + "-b" +
                       std::to_string(c.blockViews) + ".ply");
        auto r = runDensify(o);
        ASSERT_TRUE(r.ok()) << r.error().message;
        const std::string what = "budget " + std::to_string(o.memoryBudget) + ", " + std::to_string(c.threads) +
                                 " threads, blocks of " + std::to_string(c.blockViews);
        EXPECT_TRUE(bytesOf(o.out) == expected) << what;
        EXPECT_TRUE(bytesOf(fs::path(o.out) += ".vis") == expectedVis) << what;
        if (c.budget == 0) {
            // Nothing dropped over the budget: each map computed once.
            EXPECT_EQ(r->recomputed, 0u);
            EXPECT_EQ(r->sweeps, r->views);
            full = *r;
            continue;
        }
        // The ground-truth accuracy counts each view once, however often it is swept.
        ASSERT_TRUE(r->filteredAccuracy && full.filteredAccuracy && r->rawAccuracy && full.rawAccuracy);
        EXPECT_EQ(r->filteredAccuracy->estimatedPixels, full.filteredAccuracy->estimatedPixels) << what;
        EXPECT_EQ(r->rawAccuracy->medianRelativeError, full.rawAccuracy->medianRelativeError) << what;
        EXPECT_LT(r->peakResidentBytes, full.peakResidentBytes) << what;
        if (c.budget == 1000) EXPECT_GT(r->recomputed, 0u) << what;
        // Over a budget of a few views, never more than one view's worth beyond it.
        else EXPECT_LE(r->peakResidentBytes, o.memoryBudget + r->largestViewBytes) << what;
    }
}

TEST(StreamingDensify, ShardAndFuseInOneByteGiveTheSameBytes) {
    const fs::path source = test::densified().capture;
    const fs::path capture = test::scratch("streaming-shard") / "capture";
    fs::create_directories(capture);
    for (const char* sub : {"images", "sparse", "gt"}) fs::copy(source / sub, capture / sub, fs::copy_options::recursive);
    auto o = smallOptions();
    o.capture = capture;
    o.memoryBudget = 1;
    o.shard = baker::ShardSpec{0, 1};
    auto shard = runDensify(o);
    ASSERT_TRUE(shard.ok()) << shard.error().message;
    EXPECT_EQ(shard->sweeps, shard->views);
    o.shard.reset();
    o.fuse = true;
    auto fused = runDensify(o);
    ASSERT_TRUE(fused.ok()) << fused.error().message;
    EXPECT_GT(fused->recomputed, 0u);  // maps dropped over the budget are read again
    EXPECT_TRUE(bytesOf(capture / "dense" / "points.ply") == referenceBytes().first);
    EXPECT_TRUE(bytesOf(capture / "dense" / "points.ply.vis") == referenceBytes().second);
}
