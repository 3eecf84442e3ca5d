// `tessera-bake export-web` run as a user runs it: the folder it writes holds the contract's
// files, the package's bytes come back from them exactly (head.bin, then every chunk from
// its group file at the place format::webChunkGroups gives), a previous export is replaced
// whole, another folder only with --force, and a corrupt package or a missing player is
// refused with a clear error and nothing written. A stand-in player folder (--player) keeps
// this suite independent of the WebAssembly build.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <iterator>

#include "WebTestScene.h"
#include "app/ViewerTestUtil.h"
#include "support/RunTool.h"
#include "tessera/format/WebChunkGroups.h"

namespace tessera::web::test {
namespace {

using app::test::readBytes;
using app::test::shellQuote;
using app::test::writeBytes;
using tessera::test::runBake;
using tessera::test::ToolRun;

class ExportWeb : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(webTestScene().error.empty()) << webTestScene().error;
        const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        m_dir = webTestScene().dir / ("export-" + name);
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        m_player = m_dir / "player-in";
        fs::create_directories(m_player / "vendor");
        std::ofstream(m_player / "index.html") << "<!doctype html><title>stand-in</title>\n";
        std::ofstream(m_player / "main.js") << "export {};\n";
        std::ofstream(m_player / "vendor" / "fzstd.mjs") << "export {};\n";
    }
    ToolRun exportWeb(const fs::path& package, const fs::path& out, const std::string& extra = "") const {
        return runBake("export-web " + shellQuote(package.string()) + " --out " + shellQuote(out.string()) +
                       " --player " + shellQuote(m_player.string()) + (extra.empty() ? "" : " " + extra));
    }
    // Nothing beside `out` named out.tmp-*: the temporary folder is gone.
    void expectNoTemporaries(const fs::path& out) const {
        for (const auto& entry : fs::directory_iterator(out.parent_path()))
            EXPECT_EQ(entry.path().filename().string().find(out.filename().string() + ".tmp-"), std::string::npos)
                << entry.path();
    }
    fs::path m_dir, m_player;
};

TEST_F(ExportWeb, WritesTheContractFolderAndThePackageComesBackFromIt) {
    const fs::path site = m_dir / "site";
    const ToolRun run = exportWeb(webTestScene().package, site);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fs::is_regular_file(site / "index.html"));
    EXPECT_TRUE(fs::is_regular_file(site / "player" / "main.js"));
    EXPECT_TRUE(fs::is_regular_file(site / "player" / "vendor" / "fzstd.mjs"));
    EXPECT_FALSE(fs::exists(site / "player" / "index.html")) << "the page is at the top, once";
    expectNoTemporaries(site);

    const std::vector<std::byte> package = readBytes(webTestScene().package);
    const auto reader = format::PackageReader::open(webTestScene().package);
    ASSERT_TRUE(reader) << reader.error().message;

    std::ifstream manifestFile(site / "scene" / "scene.json");
    const nlohmann::json manifest = nlohmann::json::parse(manifestFile, nullptr, false);
    ASSERT_TRUE(manifest.is_object());
    EXPECT_EQ(manifest["format"], "tessera-web 1");
    EXPECT_EQ(manifest["package"], "street.tpk");
    EXPECT_EQ(manifest["views"], reader->viewCount());
    EXPECT_EQ(manifest["fileSize"], package.size());
    EXPECT_EQ(manifest["viewsPerFrame"], 4);  // the street's cameras look the same way

    // The package rebuilt from the files: head.bin at 0, each chunk at its TOC offset from
    // its group file; the padding between chunks is zero in a valid package.
    std::vector<std::byte> rebuilt(package.size(), std::byte{0});
    const std::vector<std::byte> head = readBytes(site / "scene" / "head.bin");
    ASSERT_EQ(head.size(), format::webHeadSize(reader->header()));
    std::memcpy(rebuilt.data(), head.data(), head.size());
    std::vector<std::vector<std::byte>> groups;
    for (uint32_t g = 0; g <= reader->viewCount(); ++g) {
        const fs::path file = site / "scene" / format::webGroupFileName(g);
        ASSERT_TRUE(fs::is_regular_file(file)) << file;
        groups.push_back(readBytes(file));
    }
    const auto sizes = format::webGroupSizes(reader->entries(), reader->viewCount());
    for (uint32_t g = 0; g < groups.size(); ++g) EXPECT_EQ(groups[g].size(), sizes[g]) << g;
    const auto places = format::webChunkGroups(reader->entries());
    for (size_t i = 0; i < reader->entries().size(); ++i) {
        const format::TocEntry& entry = reader->entries()[i];
        const auto& group = groups.at(places[i].group);
        ASSERT_LE(places[i].offset + entry.storedSize, group.size()) << reader->describe(i);
        std::memcpy(rebuilt.data() + entry.offset, group.data() + places[i].offset, entry.storedSize);
    }
    EXPECT_TRUE(rebuilt == package) << "the chunks put back where the TOC says are not the package";
    // Every view's camera is in index.bin, and its image is not: the first frame needs the one
    // and not the other.
    for (uint32_t v = 0; v < reader->viewCount(); ++v) {
        EXPECT_EQ(places[*reader->find(format::ChunkType::Camera, v)].group, format::kWebIndexGroup) << v;
        EXPECT_EQ(places[*reader->find(format::ChunkType::ColourImage, v)].group, 1 + v) << v;
    }
}

TEST_F(ExportWeb, ReplacesAPreviousExportButNotAnotherFolderWithoutForce) {
    const fs::path site = m_dir / "site";
    ASSERT_EQ(exportWeb(webTestScene().package, site).exitCode, 0);
    std::ofstream(site / "stale.txt") << "from before\n";
    const ToolRun again = exportWeb(webTestScene().package, site);
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_FALSE(fs::exists(site / "stale.txt")) << "the folder was merged into, not replaced";
    EXPECT_TRUE(fs::is_regular_file(site / "scene" / "scene.json"));
    expectNoTemporaries(site);

    // With a trailing slash: the same folder.
    const ToolRun slash = exportWeb(webTestScene().package, site.string() + "/");
    ASSERT_EQ(slash.exitCode, 0) << slash.output;
    EXPECT_TRUE(fs::is_regular_file(site / "scene" / "scene.json"));
    for (const auto& entry : fs::directory_iterator(site))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
    expectNoTemporaries(site);

    const fs::path other = m_dir / "other";
    fs::create_directories(other);
    std::ofstream(other / "notes.txt") << "mine\n";
    const ToolRun refused = exportWeb(webTestScene().package, other);
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
    EXPECT_TRUE(fs::exists(other / "notes.txt"));
    const ToolRun forced = exportWeb(webTestScene().package, other, "--force");
    ASSERT_EQ(forced.exitCode, 0) << forced.output;
    EXPECT_FALSE(fs::exists(other / "notes.txt"));
    EXPECT_TRUE(fs::is_regular_file(other / "scene" / "head.bin"));
    expectNoTemporaries(other);
}

TEST_F(ExportWeb, RefusesACorruptPackageAndWritesNothing) {
    std::vector<std::byte> bytes = readBytes(webTestScene().package);
    const auto reader = format::PackageReader::open(webTestScene().package);
    ASSERT_TRUE(reader);
    // A byte in the middle of view 1's image: opening the package does not see it, the full
    // check does.
    const format::TocEntry& image = reader->entries()[*reader->find(format::ChunkType::ColourImage, 1)];
    bytes[image.offset + image.storedSize / 2] ^= std::byte{0x5a};
    const fs::path corrupt = m_dir / "corrupt.tpk";
    writeBytes(corrupt, bytes);
    const fs::path site = m_dir / "site";
    const ToolRun run = exportWeb(corrupt, site);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("corrupt.tpk"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("corrupt"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(site));
    expectNoTemporaries(site);

    const ToolRun truncated = [&] {
        bytes.resize(bytes.size() / 2);
        writeBytes(corrupt, bytes);
        return exportWeb(corrupt, site);
    }();
    EXPECT_EQ(truncated.exitCode, 1) << truncated.output;
    EXPECT_NE(truncated.output.find("corrupt.tpk"), std::string::npos) << truncated.output;
    EXPECT_FALSE(fs::exists(site));
}

TEST_F(ExportWeb, AMissingPlayerIsNamed) {
    const fs::path site = m_dir / "site";
    const ToolRun run = runBake("export-web " + shellQuote(webTestScene().package.string()) + " --out " +
                                shellQuote(site.string()) + " --player " + shellQuote((m_dir / "nowhere").string()));
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find((m_dir / "nowhere").string()), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(site));
}

// An install may keep the page beside the player folder (share/tessera/web/index.html).
TEST_F(ExportWeb, FindsThePageBesideThePlayerFolder) {
    const fs::path web = m_dir / "web";
    fs::create_directories(web / "player");
    std::ofstream(web / "index.html") << "<!doctype html><title>beside</title>\n";
    std::ofstream(web / "player" / "main.js") << "export {};\n";
    const fs::path site = m_dir / "site";
    const ToolRun run = runBake("export-web " + shellQuote(webTestScene().package.string()) + " --out " +
                                shellQuote(site.string()) + " --player " + shellQuote((web / "player").string()));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    std::ifstream page(site / "index.html");
    const std::string text((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("beside"), std::string::npos) << text;
    EXPECT_TRUE(fs::is_regular_file(site / "player" / "main.js"));
}

TEST_F(ExportWeb, HelpNamesTheOptions) {
    const ToolRun run = runBake("export-web --help");
    EXPECT_EQ(run.exitCode, 0) << run.output;
    for (const char* option : {"--out", "--force", "--player"})
        EXPECT_NE(run.output.find(option), std::string::npos) << option << "\n" << run.output;
}

}  // namespace
}  // namespace tessera::web::test
