add_executable(bench_bake BakeBenchmark.cpp)
target_link_libraries(bench_bake PRIVATE tessera::baker)
tessera_project_target(bench_bake)
# `cmake --build build --target bench-bake`: bakes the default synthetic capture and prints
# the time per stage (run in build/, the capture is rendered once).
add_custom_target(bench-bake COMMAND bench_bake WORKING_DIRECTORY ${CMAKE_BINARY_DIR} USES_TERMINAL)
