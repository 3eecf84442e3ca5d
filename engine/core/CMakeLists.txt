# core: errors, logging, progress, bounded byte reading, file mapping, atomic writes, hashing,
# the programs' data folder found from their own location.
add_library(tessera_core
  src/FileIO.cpp
  src/Hash.cpp
  src/InstallPaths.cpp
  src/Log.cpp
  src/Progress.cpp
)
add_library(tessera::core ALIAS tessera_core)
target_include_directories(tessera_core PUBLIC include)
target_link_libraries(tessera_core PUBLIC fmt::fmt Threads::Threads PRIVATE PkgConfig::XXHASH)
tessera_project_target(tessera_core)
