#include "tessera/core/InstallPaths.h"

#include <system_error>

namespace tessera {

namespace fs = std::filesystem;

fs::path programDir() {
    std::error_code error;
    const fs::path program = fs::read_symlink("/proc/self/exe", error);
    if (error) return {};
    return program.parent_path();
}

namespace {

// <programDir>/../share/tessera. Without /proc the lookup falls back to the working folder's
// share/: the error of the read that follows still names the path it tried.
fs::path sharedDataDir() {
    const fs::path bin = programDir();
    return (bin.empty() ? fs::path("share") : (bin / ".." / "share")).lexically_normal() / "tessera";
}

}  // namespace

fs::path installedAssetsDir() { return sharedDataDir() / "assets"; }

fs::path installedWebPlayerDir() { return sharedDataDir() / "web" / "player"; }

}  // namespace tessera
