# What the device can do at best: the cost of the simplest full-screen passes, to read the
# renderer's pass times (tessera-view --bench) against.
add_executable(bench_device_floor DeviceFloorBenchmark.cpp)
target_link_libraries(bench_device_floor PRIVATE tessera::shell tessera::shaders CLI11::CLI11)
tessera_project_target(bench_device_floor)
