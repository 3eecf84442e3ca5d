add_executable(bench_densify DensifyBenchmark.cpp)
target_link_libraries(bench_densify PRIVATE tessera::baker)
tessera_project_target(bench_densify)
# `cmake --build build --target bench-densify`: densifies the default synthetic capture and
# prints seconds per megapixel-image (run in build/, the capture is rendered once).
add_custom_target(bench-densify COMMAND bench_densify WORKING_DIRECTORY ${CMAKE_BINARY_DIR} USES_TERMINAL)
