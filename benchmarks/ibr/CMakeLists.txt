# SWARP solver timings: factorisation per superpixel and per-frame solves.
add_executable(bench_ibr_warp WarpBenchmark.cpp)
target_link_libraries(bench_ibr_warp PRIVATE tessera::ibr benchmark::benchmark)
tessera_project_target(bench_ibr_warp)

# View selection among 100 to 10,000 views: the scan against the k-d tree (ViewIndex).
add_executable(bench_view_selection ViewSelectionBenchmark.cpp)
target_link_libraries(bench_view_selection PRIVATE tessera::ibr benchmark::benchmark)
tessera_project_target(bench_view_selection)
