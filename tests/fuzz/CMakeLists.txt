# libFuzzer targets, built only with clang. A fuzzing build instruments the libraries too:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
#         -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
#   ninja -C build-fuzz fuzz_package_reader
#   build-fuzz/bin/fuzz_package_reader -max_total_time=60 CORPUS_DIR tests/format/fixtures
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  add_executable(fuzz_package_reader PackageReaderFuzz.cpp)
  target_link_libraries(fuzz_package_reader PRIVATE tessera::format)
  target_compile_options(fuzz_package_reader PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_package_reader PRIVATE -fsanitize=fuzzer,address,undefined)
  tessera_project_target(fuzz_package_reader)
endif()
