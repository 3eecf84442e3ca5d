// `densify --shard I/N` then `densify --fuse`: the same points as one process, byte for
// byte, for several shard counts; a rerun keeps the depth maps already there; fusion refuses
// missing, corrupt and foreign depth maps with an error naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "densify/DepthMapFile.h"
#include "densify/Densify.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Progress.h"
#include "DensifyFixture.h"
#include "support/SanitizerRun.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

// A copy of the fixture's capture without its dense/ folder.
fs::path freshCopy(const std::string& name) {
    const fs::path source = test::densified().capture;
    const fs::path dir = test::scratch(name) / "capture";
    fs::create_directories(dir);
    for (const char* sub : {"images", "sparse", "gt"})
        fs::copy(source / sub, dir / sub, fs::copy_options::recursive);
    return dir;
}

std::vector<std::byte> bytesOf(const fs::path& path) {
    auto bytes = readFile(path);
    EXPECT_TRUE(bytes.ok()) << bytes.error().message;
    return bytes.ok() ? *bytes : std::vector<std::byte>{};
}

densify::DensifyOptions optionsFor(const fs::path& capture) {
    densify::DensifyOptions o;
    o.capture = capture;
    o.maxSize = 0;  // as the fixture's single-process densify
    return o;
}

Status runShards(const fs::path& capture, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i) {
        auto o = optionsFor(capture);
        o.shard = baker::ShardSpec{i, count};
        auto r = densify::runDensify(o);
        if (!r) return r.error();
    }
    return {};
}

Result<densify::DensifySummary> fuse(const fs::path& capture) {
    auto o = optionsFor(capture);
    o.fuse = true;
    return densify::runDensify(o);
}

}  // namespace

TEST(ShardedDensify, FusedShardsGiveTheSingleProcessBytes) {
    const fs::path single = test::densified().capture / "dense" / "points.ply";
    // Under the sanitizers (support/SanitizerRun.h) 3 shards only: 1 and 2 take the same
    // code paths, and each count costs a whole densify's sweeps under ASan.
    const std::vector<uint32_t> counts = test::sanitizerRun() ? std::vector<uint32_t>{3} : std::vector<uint32_t>{1, 2, 3};
    for (uint32_t n : counts) {
        const fs::path capture = freshCopy("shards-" + std::to_string(n));
        ASSERT_TRUE(runShards(capture, n).ok()) << n << " shards";
        EXPECT_FALSE(fs::exists(capture / "dense" / "points.ply")) << "a shard wrote points";
        auto r = fuse(capture);
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->densePoints, test::densified().summary.densePoints);
        EXPECT_EQ(bytesOf(capture / "dense" / "points.ply"), bytesOf(single)) << n << " shards";
        EXPECT_EQ(bytesOf(capture / "dense" / "points.ply.vis"), bytesOf(fs::path(single) += ".vis"))
            << n << " shards";
    }
}

TEST(ShardedDensify, ARerunKeepsTheDepthMapsAlreadyThere) {
    const fs::path capture = freshCopy("rerun");
    ASSERT_TRUE(runShards(capture, 2).ok());
    const fs::path map = densify::depthMapPath(capture, 0);
    ASSERT_TRUE(fs::exists(map));
    const auto before = fs::last_write_time(map);
    const auto bytes = bytesOf(map);
    ASSERT_TRUE(runShards(capture, 2).ok());
    EXPECT_EQ(fs::last_write_time(map), before) << "a depth map with the right key was computed again";
    EXPECT_EQ(bytesOf(map), bytes);
    // Fusing the same maps again leaves the points as they were, times and all: the
    // cluster chain's bake shards tell from those times that their parts are up to date.
    ASSERT_TRUE(fuse(capture).ok());
    const fs::path points = capture / "dense" / "points.ply";
    const auto fused = fs::last_write_time(points);
    const auto vis = fs::last_write_time(fs::path(points) += ".vis");
    ASSERT_TRUE(fuse(capture).ok());
    EXPECT_EQ(fs::last_write_time(points), fused);
    EXPECT_EQ(fs::last_write_time(fs::path(points) += ".vis"), vis);
}

TEST(ShardedDensify, FusionRefusesMissingCorruptAndForeignDepthMaps) {
    const fs::path capture = freshCopy("refuse");
    ASSERT_TRUE(runShards(capture, 3).ok());
    const fs::path map = densify::depthMapPath(capture, 2);
    const auto good = bytesOf(map);

    fs::remove(map);
    auto r = fuse(capture);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(map.string()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("no depth map"), std::string::npos) << r.error().message;

    auto flipped = good;
    flipped[flipped.size() / 2] ^= std::byte{0x10};
    ASSERT_TRUE(writeFileAtomic(map, flipped).ok());
    r = fuse(capture);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(map.string()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("corrupt"), std::string::npos) << r.error().message;

    ASSERT_TRUE(writeFileAtomic(map, std::vector<std::byte>(good.begin(), good.begin() + 40)).ok());
    r = fuse(capture);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(map.string()), std::string::npos) << r.error().message;

    // Maps made with other sweep options are not this densify's.
    ASSERT_TRUE(writeFileAtomic(map, good).ok());
    auto other = optionsFor(capture);
    other.fuse = true;
    other.sweep.windowRadius = 4;
    r = densify::runDensify(other);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("other options"), std::string::npos) << r.error().message;
    EXPECT_FALSE(fs::exists(capture / "dense" / "points.ply")) << "a refused fusion wrote points";

    // And with the maps whole again, fusion works.
    EXPECT_TRUE(fuse(capture).ok());
}
