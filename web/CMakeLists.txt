# The web player (docs/web.md): the page's modules and shaders (shaders/), and its core, the
# engine compiled to WebAssembly (wasm/, built by emscripten as a project of its own). Both
# land in build/share/tessera/web/player, the folder `tessera-bake export-web` copies, and
# install to <prefix>/share/tessera/web/player.
add_subdirectory(shaders)

find_program(TESSERA_EMCC emcc)
# Not in the sanitizer build by default: the WebAssembly build gets no sanitizers, and the
# release build already builds and tests it.
if(TESSERA_EMCC AND NOT TESSERA_SANITIZE AND NOT TESSERA_FUZZ_INSTRUMENT)
  set(_tessera_web_default ON)
else()
  set(_tessera_web_default OFF)
endif()
option(TESSERA_BUILD_WEB "Build the web player's WebAssembly core (needs emscripten)" ${_tessera_web_default})
if(NOT TESSERA_BUILD_WEB)
  return()
endif()
if(NOT TESSERA_EMCC)
  message(FATAL_ERROR "TESSERA_BUILD_WEB needs emscripten's emcc (Debian package emscripten), "
                      "or configure with -DTESSERA_BUILD_WEB=OFF")
endif()

# Debian's emscripten: the toolchain file beside emcc's sources, and node finding Debian's
# acorn (node-acorn) for emscripten's JavaScript optimiser.
get_filename_component(_emcc_real ${TESSERA_EMCC} REALPATH)
get_filename_component(_emscripten_root ${_emcc_real} DIRECTORY)
set(TESSERA_EMSCRIPTEN_TOOLCHAIN ${_emscripten_root}/cmake/Modules/Platform/Emscripten.cmake
    CACHE FILEPATH "emscripten's CMake toolchain file")
if(NOT EXISTS ${TESSERA_EMSCRIPTEN_TOOLCHAIN})
  message(FATAL_ERROR "web core: no emscripten toolchain file at ${TESSERA_EMSCRIPTEN_TOOLCHAIN}")
endif()
set(_node_path "$ENV{NODE_PATH}")
if(EXISTS /usr/share/nodejs/acorn)
  set(_node_path "/usr/share/nodejs:${_node_path}")
endif()

set(_player ${PROJECT_BINARY_DIR}/share/tessera/web/player)
set(_core_js ${_player}/tessera-core.js)
set(_core_wasm ${_player}/tessera-core.wasm)
include(ExternalProject)
# Built every time the tree builds (its own ninja is incremental: a no-op when nothing
# changed), since its sources are the engine's, which this project does not list.
ExternalProject_Add(tessera_web_core
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/wasm
  BINARY_DIR ${PROJECT_BINARY_DIR}/web-core
  CMAKE_COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${_node_path} ${CMAKE_COMMAND}
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${TESSERA_EMSCRIPTEN_TOOLCHAIN}
             -DCMAKE_BUILD_TYPE=Release
             -DTESSERA_WEB_PLAYER_DIR=${_player}
             -DTESSERA_WERROR=${TESSERA_WERROR}
  BUILD_COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${_node_path} ${CMAKE_COMMAND} --build <BINARY_DIR>
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  BUILD_BYPRODUCTS ${_core_js} ${_core_wasm}
  USES_TERMINAL_BUILD ON)
add_custom_target(tessera_web ALL DEPENDS tessera_web_core)
if(TARGET tessera_web_player)
  add_dependencies(tessera_web tessera_web_player)
endif()
install(FILES ${_core_js} ${_core_wasm} DESTINATION share/tessera/web/player)

# The smoke test: the synthetic street split as export-web splits it, opened by the
# WebAssembly core in node and by the same core built natively (wasm/test/CoreReference.cpp),
# which must agree on every view's decoded arrays and every frame's plan.
if(TESSERA_BUILD_TESTS AND TARGET tessera::frame)
  enable_testing()  # this folder comes before tests/ at the top
  add_executable(web_core_reference wasm/test/CoreReference.cpp wasm/src/PlayerCore.cpp wasm/src/WebJson.cpp)
  target_link_libraries(web_core_reference PRIVATE tessera::frame tessera::ibr tessera::format tessera::core
                                                   nlohmann_json::nlohmann_json)
  tessera_project_target(web_core_reference)
  find_program(TESSERA_NODE node)
  if(TESSERA_NODE)
    add_test(NAME web_core_smoke
             COMMAND ${TESSERA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/wasm/test/core-smoke.mjs
                     --bake $<TARGET_FILE:tessera-bake>
                     --reference $<TARGET_FILE:web_core_reference>
                     --core ${_player}
                     --node-modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules
                     --work ${PROJECT_BINARY_DIR}/test-output/web-core)
    set_tests_properties(web_core_smoke PROPERTIES TIMEOUT 600 LABELS "web")
  endif()
endif()
