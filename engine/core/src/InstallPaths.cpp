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

fs::path installedAssetsDir() {
    const fs::path bin = programDir();
    // Without /proc the lookup falls back to the working folder's share/: the error of the
    // read that follows still names the path it tried.
    return (bin.empty() ? fs::path("share") : (bin / ".." / "share")).lexically_normal() / "tessera" /
           "assets";
}

}  // namespace tessera
