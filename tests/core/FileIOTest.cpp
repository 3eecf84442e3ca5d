#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "tessera/core/FileIO.h"
#include "tessera/core/Hash.h"

using namespace tessera;
namespace fs = std::filesystem;

namespace {
fs::path scratchDir(const char* name) {
    fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "core" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}
size_t filesIn(const fs::path& dir) {
    size_t n = 0;
    for ([[maybe_unused]] auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}
}  // namespace

TEST(FileIO, AtomicWriteThenRead) {
    fs::path dir = scratchDir("atomic");
    ASSERT_TRUE(writeTextFileAtomic(dir / "a.txt", "hello").ok());
    auto text = readTextFile(dir / "a.txt");
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(*text, "hello");
    EXPECT_EQ(filesIn(dir), 1u);  // no temp file left behind
}

TEST(FileIO, UncommittedAtomicFileLeavesNothing) {
    fs::path dir = scratchDir("uncommitted");
    {
        auto file = AtomicFile::create(dir / "out.bin");
        ASSERT_TRUE(file.ok());
        std::byte b{1};
        ASSERT_TRUE(file->write(std::span(&b, 1)).ok());
    }
    EXPECT_EQ(filesIn(dir), 0u);
}

TEST(FileIO, MissingFileErrorNamesTheFile) {
    auto bytes = readFile("/nonexistent/tessera/file.bin");
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find("/nonexistent/tessera/file.bin"), std::string::npos);
    auto mapped = MappedFile::open("/nonexistent/x");
    EXPECT_FALSE(mapped.ok());
    EXPECT_FALSE(readFile("/").ok());  // a directory is not a file
}

TEST(FileIO, MappingMatchesContent) {
    fs::path dir = scratchDir("map");
    ASSERT_TRUE(writeTextFileAtomic(dir / "m.txt", "mapped bytes").ok());
    auto mapped = MappedFile::open(dir / "m.txt");
    ASSERT_TRUE(mapped.ok());
    EXPECT_EQ(mapped->bytes().size(), 12u);
    EXPECT_EQ(hash64(mapped->bytes()), hash64(std::string_view("mapped bytes")));
}

// A writer killed mid-write (SIGKILL: no handler, no destructor runs) leaves no temp file: the
// temporary is unnamed until commit().
TEST(FileIO, WriterKilledMidWriteLeavesNothing) {
    fs::path dir = scratchDir("killed");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        auto file = AtomicFile::create(dir / "out.tpk");
        if (!file.ok()) ::_exit(2);
        std::vector<std::byte> bytes(1 << 16, std::byte{7});
        if (!file->write(bytes).ok()) ::_exit(3);
        ::raise(SIGKILL);
        ::_exit(4);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
    EXPECT_EQ(filesIn(dir), 0u);
}

TEST(FileIO, OutputFileChecksComeFirst) {
    fs::path dir = scratchDir("outcheck");
    EXPECT_TRUE(checkOutputFile(dir / "new.tpk", "--out").ok());
    ASSERT_TRUE(writeTextFileAtomic(dir / "old.tpk", "x").ok());
    EXPECT_TRUE(checkOutputFile(dir / "old.tpk", "--out").ok());  // replaced atomically

    auto folder = checkOutputFile(dir, "--out");
    ASSERT_FALSE(folder.ok());
    EXPECT_NE(folder.error().message.find(dir.string()), std::string::npos) << folder.error().message;
    EXPECT_NE(folder.error().message.find("--out"), std::string::npos) << folder.error().message;
    auto device = checkOutputFile("/dev/full", "--out");
    ASSERT_FALSE(device.ok());
    EXPECT_NE(device.error().message.find("/dev/full"), std::string::npos);
    auto noParent = checkOutputFile(dir / "missing" / "x.tpk", "--out");
    ASSERT_FALSE(noParent.ok());
    EXPECT_NE(noParent.error().message.find("does not exist"), std::string::npos)
        << noParent.error().message;
    auto underFile = checkOutputFile(dir / "old.tpk" / "x.tpk", "--out");
    EXPECT_FALSE(underFile.ok());

    // An atomic write refuses to replace a device node or a folder.
    EXPECT_FALSE(writeTextFileAtomic("/dev/full", "x").ok());
    EXPECT_FALSE(writeTextFileAtomic(dir, "x").ok());
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(FileIO, OutputFolderChecks) {
    fs::path dir = scratchDir("outdir");
    EXPECT_TRUE(checkOutputDirectory(dir, "--out").ok());
    EXPECT_TRUE(checkOutputDirectory(dir / "a" / "b", "--out").ok());  // created later
    ASSERT_TRUE(writeTextFileAtomic(dir / "file", "x").ok());
    auto file = checkOutputDirectory(dir / "file", "--out");
    ASSERT_FALSE(file.ok());
    EXPECT_NE(file.error().message.find("not a folder"), std::string::npos) << file.error().message;
    EXPECT_FALSE(checkOutputDirectory(dir / "file" / "sub", "--out").ok());
}
