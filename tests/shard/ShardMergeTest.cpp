// `tessera-bake bake --shard I/N` and `tessera-bake merge` on a tiny synthetic street (8
// views, 240x160): the merged package is byte-identical to the single bake for N = 1, 2, 3
// and 7, whatever --threads each task used; merge refuses what is not one whole bake,
// naming the file, and writes nothing. Each set of shards is baked once and shared by the
// tests that read it.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/RunTool.h"
#include "support/SynthTestCapture.h"
#include "tessera/core/FileIO.h"
#include "tessera/format/PackageReader.h"
#include "tessera/format/PackageVerify.h"

namespace fs = std::filesystem;

namespace {

using tessera::test::ToolRun;

ToolRun bakeTool(const std::string& arguments) { return tessera::test::runBake("--quiet " + arguments); }

fs::path scratch(const std::string& name) {
    auto dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "shard" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path makeCapture(const std::string& name, uint64_t seed) {
    auto capture = tessera::test::synthTestCapture(
        {.views = 8, .testViews = 2, .width = 240, .height = 160, .samples = 1, .seed = seed},
        tessera::test::processFolder("shard", name));
    if (!capture) throw std::runtime_error(capture.error().message);
    return *capture;
}

// --neighbours 3: each shard computes only its views and their 3 nearest, so the subset
// path is what is tested (with the default every view scores against all 7 others).
const std::string kOptions = " --neighbours 3";

struct Fixture {
    fs::path capture;
    fs::path single;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture out;
        out.capture = makeCapture("street", 1);
        out.single = scratch("single") / "scene.tpk";
        const ToolRun run = bakeTool("bake " + out.capture.string() + kOptions + " --threads 2 --out " + out.single.string());
        if (run.exitCode != 0) throw std::runtime_error(run.output);
        return out;
    }();
    return f;
}

std::vector<std::byte> bytesOf(const fs::path& path) {
    auto bytes = tessera::readFile(path);
    EXPECT_TRUE(bytes.ok()) << path;
    return bytes.ok() ? *bytes : std::vector<std::byte>{};
}

// Bakes every shard of N into dir; returns their paths.
std::vector<fs::path> bakeShards(const fs::path& capture, const fs::path& dir, int count,
                                 const std::string& options = kOptions) {
    std::vector<fs::path> parts;
    for (int i = 0; i < count; ++i) {
        parts.push_back(dir / ("part-" + std::to_string(i) + ".tpk"));
        // Alternate thread counts: the bytes must not depend on them.
        const std::string threads = i % 2 ? " --threads 1" : " --threads 2";
        const ToolRun run = bakeTool("bake " + capture.string() + options + threads + " --shard " +
                                 std::to_string(i) + "/" + std::to_string(count) + " --out " +
                                 parts.back().string());
        EXPECT_EQ(run.exitCode, 0) << run.output;
    }
    return parts;
}

// The fixture capture's shards of N with kOptions, baked once per process and shared by the
// tests that only read them (merged, verified, refused in combinations), in shard/nN/.
const std::vector<fs::path>& fixtureShards(int count) {
    static std::map<int, std::vector<fs::path>> baked;
    auto it = baked.find(count);
    if (it == baked.end())
        it = baked.emplace(count, bakeShards(fixture().capture, scratch("n" + std::to_string(count)), count)).first;
    return it->second;
}

std::string joined(const std::vector<fs::path>& paths) {
    std::string out;
    for (const auto& p : paths) {
        out += ' ';
        out += p.string();
    }
    return out;
}

void expectRefused(const ToolRun& run, const fs::path& out, std::initializer_list<std::string> parts) {
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_EQ(run.output.rfind("error: ", 0), 0u) << run.output;
    for (const std::string& part : parts)
        EXPECT_NE(run.output.find(part), std::string::npos) << "missing '" << part << "' in: " << run.output;
    EXPECT_FALSE(fs::exists(out)) << out;
}

}  // namespace

TEST(ShardMerge, MergedShardsAreByteIdenticalToTheSingleBake) {
    const Fixture& f = fixture();
    const auto expected = bytesOf(f.single);
    ASSERT_FALSE(expected.empty());
    for (int count : {1, 2, 3, 7}) {
        const auto& parts = fixtureShards(count);
        // Given in reverse: merge orders them by their shard index, not by argument order.
        std::vector<fs::path> reversed(parts.rbegin(), parts.rend());
        const fs::path merged = parts[0].parent_path() / "merged.tpk";
        const ToolRun run = bakeTool("merge" + joined(reversed) + " --out " + merged.string());
        ASSERT_EQ(run.exitCode, 0) << run.output;
        EXPECT_TRUE(bytesOf(merged) == expected) << "N = " << count << ": merged package differs from the single bake";
    }
}

TEST(ShardMerge, DefaultNeighboursToo) {
    const Fixture& f = fixture();
    const fs::path dir = scratch("default-neighbours");
    const fs::path single = dir / "single.tpk";
    ASSERT_EQ(bakeTool("bake " + f.capture.string() + " --threads 1 --out " + single.string()).exitCode, 0);
    const auto parts = bakeShards(f.capture, dir, 3, "");
    const fs::path merged = dir / "merged.tpk";
    ASSERT_EQ(bakeTool("merge" + joined(parts) + " --out " + merged.string()).exitCode, 0);
    EXPECT_TRUE(bytesOf(merged) == bytesOf(single));
}

// A shard is a package of the same format that verifies on its own: its views only.
TEST(ShardMerge, AShardIsAValidPackageOfItsViews) {
    const auto& parts = fixtureShards(3);
    uint32_t views = 0;
    for (const auto& part : parts) {
        auto reader = tessera::format::PackageReader::open(part);
        ASSERT_TRUE(reader.ok()) << reader.error().message;
        EXPECT_TRUE(tessera::format::verifyPackage(*reader).ok()) << part;
        EXPECT_GE(reader->viewCount(), 2u);  // 8 views in 3 shards: 2, 3, 3
        views += reader->viewCount();
        auto meta = reader->metadata();
        ASSERT_TRUE(meta.ok());
        EXPECT_EQ((*meta)["shard"]["count"], 3);
        EXPECT_EQ((*meta)["views"].size(), 8u);  // the whole bake's view list
    }
    EXPECT_EQ(views, 8u);
}

TEST(ShardMerge, RefusesWhatIsNotOneWholeBake) {
    const Fixture& f = fixture();
    const fs::path dir = scratch("refusals");
    const auto& parts = fixtureShards(3);
    const fs::path out = dir / "merged.tpk";

    expectRefused(bakeTool("merge " + parts[0].string() + " " + parts[2].string() + " --out " + out.string()), out,
                  {"shard 1 of 3 is missing"});
    expectRefused(bakeTool("merge" + joined(parts) + " " + parts[1].string() + " --out " + out.string()), out,
                  {parts[1].string(), "shard 1 of 3 is given twice"});
    expectRefused(bakeTool("merge " + f.single.string() + " --out " + out.string()), out,
                  {f.single.string(), "not a shard package"});

    // Another shard count, other options, another capture.
    const fs::path other = scratch("refusals-other");
    const auto& halves = fixtureShards(2);
    expectRefused(bakeTool("merge " + parts[0].string() + " " + halves[1].string() + " --out " + out.string()), out,
                  {halves[1].string(), "shard 1 of 2", "different sharded bakes"});
    const fs::path sigma = other / "sigma.tpk";
    ASSERT_EQ(bakeTool("bake " + f.capture.string() + kOptions + " --sigma-geom 2 --shard 1/3 --out " +
                       sigma.string()).exitCode, 0);
    expectRefused(bakeTool("merge " + parts[0].string() + " " + sigma.string() + " " + parts[2].string() +
                           " --out " + out.string()),
                  out, {sigma.string(), "different options"});
    const fs::path capture2 = makeCapture("street-seed2", 2);
    const fs::path foreign = other / "foreign.tpk";
    ASSERT_EQ(bakeTool("bake " + capture2.string() + kOptions + " --shard 1/3 --out " + foreign.string()).exitCode, 0);
    expectRefused(bakeTool("merge " + parts[0].string() + " " + foreign.string() + " " + parts[2].string() +
                           " --out " + out.string()),
                  out, {foreign.string(), "different capture"});

    // A flipped byte in the middle of a shard (inside a chunk or its padding).
    auto bytes = bytesOf(parts[1]);
    ASSERT_GT(bytes.size(), 1000u);
    bytes[bytes.size() / 2] ^= std::byte{0x40};
    const fs::path corrupt = other / "corrupt.tpk";
    ASSERT_TRUE(tessera::writeFileAtomic(corrupt, bytes).ok());
    expectRefused(bakeTool("merge " + parts[0].string() + " " + corrupt.string() + " " + parts[2].string() +
                           " --out " + out.string()),
                  out, {corrupt.string(), "corrupt shard"});
    // Not a package at all.
    const fs::path text = other / "notes.tpk";
    ASSERT_TRUE(tessera::writeTextFileAtomic(text, "hello").ok());
    expectRefused(bakeTool("merge " + text.string() + " --out " + out.string()), out, {text.string()});
}

// An --out that is one of the inputs, by its own path or another path to the same file (a
// hard link), is refused and the shard is left as it was.
TEST(ShardMerge, RefusesAnOutputThatIsOneOfItsInputs) {
    const auto& parts = fixtureShards(3);
    const fs::path dir = scratch("out-is-input");
    const auto before = bytesOf(parts[0]);
    for (const fs::path& out : {parts[0], dir / "link.tpk"}) {
        if (out != parts[0]) fs::create_hard_link(parts[0], out);
        const ToolRun run = bakeTool("merge" + joined(parts) + " --out " + out.string());
        EXPECT_EQ(run.exitCode, 1) << run.output;
        EXPECT_NE(run.output.find("--out is the input shard " + parts[0].string()), std::string::npos) << run.output;
        EXPECT_EQ(bytesOf(parts[0]), before);
    }
    // The chain still merges from the same shards.
    const fs::path merged = dir / "merged.tpk";
    const ToolRun run = bakeTool("merge" + joined(parts) + " --out " + merged.string());
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(bytesOf(merged), bytesOf(fixture().single));
}

TEST(ShardMerge, BadShardSpecsAreRefusedBeforeAnyWork) {
    const Fixture& f = fixture();
    const fs::path out = scratch("bad-spec") / "part.tpk";
    for (const char* spec : {"3/3", "1", "a/b", "-1/3", "0/0", "1/3x"})
        expectRefused(bakeTool("bake " + f.capture.string() + " --shard " + spec + " --out " + out.string()), out,
                      {"--shard", spec});
    expectRefused(bakeTool("bake " + f.capture.string() + " --shard 0/9 --out " + out.string()), out,
                  {"--shard 0/9", "only 8 views"});
}
