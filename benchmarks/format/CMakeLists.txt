# Opening packages of 100 to 10,000 views: header, TOC and every camera.
add_executable(bench_package_open PackageOpenBenchmark.cpp)
target_link_libraries(bench_package_open PRIVATE tessera::format benchmark::benchmark)
tessera_project_target(bench_package_open)
