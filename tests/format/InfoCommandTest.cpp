// Runs the real `tessera-bake info` binary on a package and on a corrupt file.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "SamplePackage.h"
#include "support/RunTool.h"
#include "tessera/format/PackageReader.h"

namespace {

using InfoRun = tessera::test::ToolRun;

InfoRun runInfo(const std::string& arguments) { return tessera::test::runBake("info " + arguments); }

std::filesystem::path outputDir() {
    const std::filesystem::path dir = TESSERA_TEST_OUTPUT_DIR "/format-info";
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace

TEST(InfoCommand, PrintsHeaderViewsAndChunkSizes) {
    const auto path = outputDir() / "sample.tpk";
    ASSERT_TRUE(tessera::format::testing::sampleWriter().write(path).ok());
    const InfoRun text = runInfo(path.string());
    EXPECT_EQ(text.exitCode, 0) << text.output;
    EXPECT_NE(text.output.find(fmt::format("version 1.{}", tessera::format::kMinorVersion)), std::string::npos)
        << text.output;
    EXPECT_NE(text.output.find("view_1.jpg"), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("WARP_MESHES"), std::string::npos) << text.output;

    const InfoRun json = runInfo(path.string() + " --json");
    ASSERT_EQ(json.exitCode, 0) << json.output;
    const auto parsed = nlohmann::json::parse(json.output, nullptr, false);
    ASSERT_FALSE(parsed.is_discarded()) << json.output;
    EXPECT_EQ(parsed["views"].size(), tessera::format::testing::kSampleViews);
    EXPECT_EQ(parsed["file_size"], std::filesystem::file_size(path));
    EXPECT_EQ(parsed["views"][0]["superpixels"], 4);
    EXPECT_TRUE(parsed["chunk_types"].contains("LABEL_MAP"));
}

TEST(InfoCommand, CorruptFileIsOneErrorLine) {
    const auto path = outputDir() / "corrupt.tpk";
    std::ofstream(path) << "this is not a package, just text of some length\n";
    const InfoRun run = runInfo(path.string());
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.output.rfind("error: " + path.string() + ":", 0), 0u) << run.output;
    const InfoRun missing = runInfo((outputDir() / "missing.tpk").string());
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("error:"), std::string::npos);
}

// --verify reads every byte: a flip in a chunk that plain `info` never decodes is an error
// naming the file and the chunk.
TEST(InfoCommand, VerifyFindsAFlipThatPlainInfoDoesNot) {
    const auto path = outputDir() / "flipped.tpk";
    auto bytes = tessera::format::testing::sampleWriter().serialize();
    ASSERT_TRUE(bytes.ok());
    auto reader = tessera::format::PackageReader::fromBytes(*bytes, "x");
    ASSERT_TRUE(reader.ok());
    const auto index = reader->find(tessera::format::ChunkType::DepthSamples, 1);
    ASSERT_TRUE(index.has_value());
    (*bytes)[reader->entries()[*index].offset + 3] ^= std::byte{0x10};
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes->data()), std::streamsize(bytes->size()));

    const InfoRun plain = runInfo(path.string());
    EXPECT_EQ(plain.exitCode, 0) << plain.output;  // what plain info reads is intact
    const InfoRun verify = runInfo(path.string() + " --verify");
    EXPECT_EQ(verify.exitCode, 1) << verify.output;
    EXPECT_NE(verify.output.find("DEPTH_SAMPLES, view 1"), std::string::npos) << verify.output;
    EXPECT_NE(verify.output.find("error: " + path.string() + ": corrupt"), std::string::npos)
        << verify.output;

    const auto good = outputDir() / "good.tpk";
    ASSERT_TRUE(tessera::format::testing::sampleWriter().write(good).ok());
    const InfoRun ok = runInfo(good.string() + " --verify");
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_NE(ok.output.find("verified"), std::string::npos) << ok.output;
}
