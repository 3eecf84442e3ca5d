// The programs' assets are found from the program's own folder: a test executable in
// build/bin finds the build tree's share/tessera/assets, laid out as an installed prefix.
#include <gtest/gtest.h>

#include <filesystem>

#include "tessera/core/InstallPaths.h"

using namespace tessera;
namespace fs = std::filesystem;

TEST(InstallPaths, ProgramDirIsTheFolderOfThisExecutable) {
    EXPECT_EQ(fs::canonical(programDir()), fs::canonical(TESSERA_BIN_DIR));
}

TEST(InstallPaths, AssetsSitInShareBesideBin) {
    const fs::path assets = installedAssetsDir();
    EXPECT_EQ(assets, (programDir().parent_path() / "share" / "tessera" / "assets").lexically_normal());
    EXPECT_TRUE(fs::exists(assets / "scenes" / "street.json")) << assets;
}
