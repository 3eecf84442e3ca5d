cmake_minimum_required(VERSION 3.25)
project(Tessera VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the baker and the runtime are useless slow.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TESSERA_WERROR "Treat warnings in project code as errors" OFF)
option(TESSERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESSERA_BUILD_TESTS "Build the test suite" ON)
option(TESSERA_BUILD_BENCHMARKS "Build the benchmarks" ON)
# The engine, tessera-view and tessera-edit need no OpenCV; the baker needs it with contrib.
option(TESSERA_BUILD_BAKER "Build tessera-bake (needs OpenCV with contrib: ximgproc, quality)" ON)
# The tests and benchmarks bake their captures: they need the baker.
foreach(part TESTS BENCHMARKS)
  if(TESSERA_BUILD_${part} AND NOT TESSERA_BUILD_BAKER)
    message(FATAL_ERROR "TESSERA_BUILD_${part} needs TESSERA_BUILD_BAKER (they bake their "
      "captures): for the engine and the viewer alone, configure with -DTESSERA_BUILD_BAKER=OFF "
      "-DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_BENCHMARKS=OFF")
  endif()
endforeach()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(TesseraDependencies)
include(TesseraWarnings)
include(TesseraShaders)

option(TESSERA_FUZZ_INSTRUMENT "Instrument every library for libFuzzer's coverage (clang)" OFF)

# Undefined behaviour halts the program (-fno-sanitize-recover): a sanitizer finding fails
# the test that reached it instead of scrolling past in its log.
if(TESSERA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
# Coverage instrumentation only (no libFuzzer main), so that the fuzz targets see into the
# libraries while the test executables, linked with ASan, still get their own main (ASan's
# runtime supplies no-op coverage callbacks). Added after project() so that CMake's own
# compiler checks link without it.
if(TESSERA_FUZZ_INSTRUMENT)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES Clang)
    message(FATAL_ERROR "TESSERA_FUZZ_INSTRUMENT needs clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The programs find their assets relative to their own file (tessera/core/InstallPaths.h):
# build/share/tessera/assets beside build/bin, as in an installed prefix.
include(TesseraAssets)

add_subdirectory(shaders)
add_subdirectory(engine)
if(TESSERA_BUILD_BAKER)
  add_subdirectory(baker)
endif()
add_subdirectory(editor)
# The web player: its page, shaders and WebAssembly core (TESSERA_BUILD_WEB, docs/web.md).
add_subdirectory(web)

if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TESSERA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(TesseraInstall)
