#include <gtest/gtest.h>

#include <filesystem>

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
