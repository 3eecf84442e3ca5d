#pragma once
// Where the programs find their data: relative to their own file, never a path compiled in,
// so that an installed prefix can be moved anywhere and the build tree works the same way.
// A program in <prefix>/bin reads <prefix>/share/tessera/assets; the build links the source
// tree's assets/ into build/share/tessera/assets beside build/bin (cmake/TesseraAssets.cmake).

#include <filesystem>

namespace tessera {

// The folder holding the running program (/proc/self/exe's target); empty if unreadable.
std::filesystem::path programDir();

// <programDir>/../share/tessera/assets, normalised; returned whether or not it exists, so
// that a read under it fails with an error naming the path it looked at.
std::filesystem::path installedAssetsDir();

// <programDir>/../share/tessera/web/player, normalised: the web player (the page, its ES
// modules, the WebAssembly core and the compiled shaders) that `tessera-bake export-web`
// copies. The build writes it into build/share/tessera/web/player beside build/bin; the
// install puts it at <prefix>/share/tessera/web/player. Returned whether or not it exists.
std::filesystem::path installedWebPlayerDir();

}  // namespace tessera
