# The baker: capture import, COLMAP I/O, the synthetic capture, and (baker issue) the
# pipeline import -> superpixels -> depth samples -> depth synthesis -> geometry ->
# selection -> pack. May use OpenCV; the engine never does.
#
# Each module lists its own sources in its folder's CMakeLists.txt and appends them to
# tessera_baker_lib.
add_library(tessera_baker_lib STATIC commands/CommandRegistry.cpp)
add_library(tessera::baker ALIAS tessera_baker_lib)
target_include_directories(tessera_baker_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_baker_lib PUBLIC
  tessera::core tessera::format tessera::ibr
  CLI11::CLI11 nlohmann_json::nlohmann_json Eigen3::Eigen TBB::tbb ${OpenCV_LIBS}
  PkgConfig::EXIF)
target_compile_definitions(tessera_baker_lib PUBLIC
  TESSERA_VERSION="${PROJECT_VERSION}")
tessera_project_target(tessera_baker_lib)

add_subdirectory(colmap)
add_subdirectory(synth)
add_subdirectory(commands)
add_subdirectory(stages)
add_subdirectory(pipeline)
add_subdirectory(capture)
add_subdirectory(densify)

add_executable(tessera-bake main.cpp)
target_link_libraries(tessera-bake PRIVATE tessera::baker)
tessera_project_target(tessera-bake)
