# Benchmarks (Google Benchmark and whole-pipeline timings). Not part of ctest.

add_subdirectory(ibr)
add_subdirectory(format)
add_subdirectory(bake)
add_subdirectory(densify)
add_subdirectory(edit)
add_subdirectory(vulkan)
