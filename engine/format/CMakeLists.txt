# format: the scene package (.tpk) reader and writer. No Vulkan, no OpenCV; safe for
# untrusted input.
add_library(tessera_format
  src/ChunkCodecs.cpp
  src/ChunkDecoders.cpp
  src/ChunkLayouts.cpp
  src/PackageReader.cpp
  src/PackageStream.cpp
  src/PackageVerify.cpp
  src/PackageWriter.cpp
  src/ViewExposure.cpp
  src/WebChunkGroups.cpp
)
add_library(tessera::format ALIAS tessera_format)
target_include_directories(tessera_format PUBLIC include)
target_link_libraries(tessera_format PUBLIC tessera::core nlohmann_json::nlohmann_json
                                     PRIVATE PkgConfig::ZSTD PkgConfig::XXHASH draco::draco TBB::tbb)
tessera_project_target(tessera_format)
