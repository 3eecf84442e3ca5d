# format: the scene package (.tpk) reader and writer. No Vulkan, no OpenCV; safe for
# untrusted input.
set(_tessera_format_reader
  src/ChunkDecoders.cpp
  src/ChunkLayouts.cpp
  src/PackageReader.cpp
  src/ViewExposure.cpp
  src/WebChunkGroups.cpp
  src/ZstdFrame.cpp
)
if(EMSCRIPTEN)
  # The web player's build (web/wasm): the reader alone, its zstd and Draco decoding done by
  # the browser's JavaScript libraries (src/ChunkCodecsWeb.cpp); no writer, no verifier.
  add_library(tessera_format ${_tessera_format_reader} src/ChunkCodecsWeb.cpp)
  target_link_libraries(tessera_format PUBLIC tessera::core nlohmann_json::nlohmann_json
                                       PRIVATE PkgConfig::XXHASH)
else()
  add_library(tessera_format
    ${_tessera_format_reader}
    src/ChunkCodecs.cpp
    src/PackageStream.cpp
    src/PackageVerify.cpp
    src/PackageWriter.cpp
  )
  target_link_libraries(tessera_format PUBLIC tessera::core nlohmann_json::nlohmann_json
                                       PRIVATE PkgConfig::ZSTD PkgConfig::XXHASH draco::draco TBB::tbb)
endif()
add_library(tessera::format ALIAS tessera_format)
target_include_directories(tessera_format PUBLIC include)
tessera_project_target(tessera_format)
