# SWARP solver timings: factorisation per superpixel and per-frame solves.
add_executable(bench_ibr_warp WarpBenchmark.cpp)
target_link_libraries(bench_ibr_warp PRIVATE tessera::ibr benchmark::benchmark)
tessera_project_target(bench_ibr_warp)
