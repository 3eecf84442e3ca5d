# The baker: one static library per concern, each with its public headers under
# <lib>/include/<lib>/ and its sources and private headers under <lib>/src/. A library
# includes only what it links, so the build holds the direction (an arrow: "uses"):
#
#   colmap                          COLMAP models, camera models, spill files
#   import   -> colmap              stage 1: the capture read into views
#   stages   -> import              stages 2-6: superpixels ... geometry, selection
#   shard    -> import              spatial order, shard packages, merge
#   package  -> stages, shard       stage 7: the package writer
#   bake     -> package, stages, shard, import    the driver and its reports
#   densify  -> shard, import       dense points for a capture
#   capture  -> import, colmap      photos -> calibrated capture (runs COLMAP)
#   synth    -> colmap              the synthetic capture
#   commands -> everything above    tessera-bake's subcommands
#
# tessera::baker links them all, for the tests and benchmarks. May use OpenCV; the engine
# never does.

# tessera_baker_library(NAME SOURCES...): the static library tessera_baker_NAME (alias
# tessera::baker_NAME) from NAME/src/SOURCES, its public headers in NAME/include.
function(tessera_baker_library name)
  list(TRANSFORM ARGN PREPEND src/)
  add_library(tessera_baker_${name} STATIC ${ARGN})
  add_library(tessera::baker_${name} ALIAS tessera_baker_${name})
  target_include_directories(tessera_baker_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  tessera_project_target(tessera_baker_${name})
endfunction()

add_subdirectory(colmap)
add_subdirectory(import)
add_subdirectory(stages)
add_subdirectory(shard)
add_subdirectory(package)
add_subdirectory(bake)
add_subdirectory(densify)
add_subdirectory(capture)
add_subdirectory(synth)
add_subdirectory(commands)

# The whole baker, with the third-party libraries its headers use.
add_library(tessera_baker INTERFACE)
add_library(tessera::baker ALIAS tessera_baker)
target_link_libraries(tessera_baker INTERFACE
  tessera::baker_colmap tessera::baker_import tessera::baker_stages tessera::baker_shard
  tessera::baker_package tessera::baker_bake tessera::baker_densify tessera::baker_capture
  tessera::baker_synth tessera::baker_commands
  tessera::core tessera::format tessera::ibr
  CLI11::CLI11 nlohmann_json::nlohmann_json Eigen3::Eigen TBB::tbb ${OpenCV_LIBS})

add_executable(tessera-bake main.cpp)
target_link_libraries(tessera-bake PRIVATE tessera::baker_commands)
target_compile_definitions(tessera-bake PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
tessera_project_target(tessera-bake)
