add_executable(bench_relabel RelabelBenchmark.cpp)
target_link_libraries(bench_relabel PRIVATE tessera::shell tessera::renderer tessera::editor_core CLI11::CLI11)
tessera_project_target(bench_relabel)
