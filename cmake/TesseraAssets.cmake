# The build tree laid out as an installed prefix: build/share/tessera/assets beside build/bin,
# a link to the source tree's assets/ (a copy where links cannot be made), so that programs,
# tests and benchmarks in build/bin find their assets as an installed program does
# (tessera/core/InstallPaths.h) and an edit to a recipe needs no rebuild.
set(TESSERA_BUILD_ASSETS_DIR ${CMAKE_BINARY_DIR}/share/tessera/assets)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/tessera)
if(NOT IS_SYMLINK ${TESSERA_BUILD_ASSETS_DIR})
  file(REMOVE_RECURSE ${TESSERA_BUILD_ASSETS_DIR})
endif()
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/assets ${TESSERA_BUILD_ASSETS_DIR} SYMBOLIC COPY_ON_ERROR)
