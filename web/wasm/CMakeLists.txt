# The web player's core (tessera-core.js + tessera-core.wasm): the engine's own package
# reader, view decoding and frame planning (engine/core, format, ibr, frame) compiled by
# emscripten, with a JavaScript API (src/Bindings.cpp) for the player in web/player. A project
# of its own, configured with emscripten's toolchain by web/CMakeLists.txt (ExternalProject).
#
# Third-party code: the header-only libraries from the Debian packages in /usr/include, seen
# through a folder of links to exactly those headers (so no other system header reaches the
# WebAssembly compile); zstd and Draco are decoded by the npm libraries fzstd and draco3d
# (engine/format/src/ChunkCodecsWeb.cpp); stb_image is compiled here from Debian's header.
cmake_minimum_required(VERSION 3.25)
project(TesseraWeb LANGUAGES C CXX)

if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/wasm builds with emscripten's toolchain (web/CMakeLists.txt configures it)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# TESSERA_WEB_OPT: -Os, smaller to download than -O2 and no slower on the test scene. Exceptions as WebAssembly's own (-fwasm-exceptions: free until one is thrown): the
# engine reports errors as Result values, but a few readers of untrusted JSON catch what
# nlohmann::json throws (frame/TestCamera.cpp), and without catching, a throw would abort the
# whole module instead of naming the problem.
set(TESSERA_WEB_OPT -Os CACHE STRING "The WebAssembly build's optimisation flag (-O2, -Os, -Oz)")
set(CMAKE_CXX_FLAGS_RELEASE "${TESSERA_WEB_OPT} -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "${TESSERA_WEB_OPT} -DNDEBUG")
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)

get_filename_component(TESSERA_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(TESSERA_SYSTEM_INCLUDE_DIR /usr/include CACHE PATH "Where the Debian header-only libraries are")
set(TESSERA_WEB_PLAYER_DIR ${CMAKE_BINARY_DIR}/player CACHE PATH "Where tessera-core.js/.wasm go")
set(TESSERA_WERROR OFF CACHE BOOL "Treat warnings in project code as errors")

# The header-only dependencies: links to each library's headers, nothing else of /usr/include.
set(deps ${CMAKE_BINARY_DIR}/deps/include)
file(MAKE_DIRECTORY ${deps})
foreach(link
    "Eigen=eigen3/Eigen"
    "nlohmann=nlohmann"
    "fmt=fmt"
    "xxhash.h=xxhash.h"
    "xxh3.h=xxh3.h"
    "nanoflann.hpp=nanoflann.hpp"
    "stb_image.h=stb/stb_image.h")
  string(REPLACE "=" ";" pair "${link}")
  list(GET pair 0 name)
  list(GET pair 1 target)
  if(NOT EXISTS ${TESSERA_SYSTEM_INCLUDE_DIR}/${target})
    message(FATAL_ERROR "web/wasm: ${TESSERA_SYSTEM_INCLUDE_DIR}/${target} is missing (scripts/setup installs it)")
  endif()
  file(CREATE_LINK ${TESSERA_SYSTEM_INCLUDE_DIR}/${target} ${deps}/${name} SYMBOLIC)
endforeach()

# The imported targets the engine's CMake files name, as the native build finds them.
function(tessera_web_dependency name)
  cmake_parse_arguments(ARG "" "" "DEFINITIONS" ${ARGN})
  add_library(${name} INTERFACE IMPORTED)
  set_target_properties(${name} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${deps})
  if(ARG_DEFINITIONS)
    set_target_properties(${name} PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${ARG_DEFINITIONS}")
  endif()
endfunction()
tessera_web_dependency(fmt::fmt DEFINITIONS FMT_HEADER_ONLY)
tessera_web_dependency(nlohmann_json::nlohmann_json)
tessera_web_dependency(Eigen3::Eigen)
tessera_web_dependency(nanoflann::nanoflann)
tessera_web_dependency(PkgConfig::XXHASH DEFINITIONS XXH_INLINE_ALL)
tessera_web_dependency(PkgConfig::STB)
add_library(Threads::Threads INTERFACE IMPORTED)  # no threads: the frame core runs serially

include(${TESSERA_SOURCE_DIR}/cmake/TesseraWarnings.cmake)
add_subdirectory(${TESSERA_SOURCE_DIR}/engine/core engine/core)
add_subdirectory(${TESSERA_SOURCE_DIR}/engine/format engine/format)
add_subdirectory(${TESSERA_SOURCE_DIR}/engine/ibr engine/ibr)
add_subdirectory(${TESSERA_SOURCE_DIR}/engine/frame engine/frame)
# shaders/SharedTypes.h, which the frame core's headers name (its CMake file says it from the
# top of the native tree).
target_include_directories(tessera_frame PUBLIC ${TESSERA_SOURCE_DIR}/shaders)

add_executable(tessera-core
  src/Bindings.cpp
  src/PlayerCore.cpp
  src/WebJson.cpp
  src/StbImage.cpp)
target_link_libraries(tessera-core PRIVATE tessera::frame tessera::ibr tessera::format tessera::core
                                           nlohmann_json::nlohmann_json PkgConfig::STB)
tessera_project_target(tessera-core)
set_target_properties(tessera-core PROPERTIES SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${TESSERA_WEB_PLAYER_DIR})
target_link_options(tessera-core PRIVATE
  --bind
  ${TESSERA_WEB_OPT}
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createTesseraCore
  -sALLOW_MEMORY_GROWTH=1
  # The browser only (node runs it too, given wasmBinary: wasm/test/core-smoke.mjs).
  -sENVIRONMENT=web,worker
  -sFILESYSTEM=0
  "SHELL:--pre-js ${CMAKE_CURRENT_SOURCE_DIR}/src/codecs.js")
set_property(TARGET tessera-core APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/codecs.js)
