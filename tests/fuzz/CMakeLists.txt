# libFuzzer targets, built only with clang, and run by ctest as tests named fuzz_* (label
# "fuzz"): each for TESSERA_FUZZ_SECONDS on a copy of its seed corpus (corpus/<target>/). A
# crash, hang, leak or runaway allocation fails the test and leaves the reproducer in
# <build>/fuzz/<target>/artifacts/ (run-fuzzer.sh prints its path and how to replay it).
#
# scripts/test-sanitizers builds them in build-san, where TESSERA_FUZZ_INSTRUMENT gives the
# libraries coverage instrumentation and TESSERA_SANITIZE adds ASan + UBSan. By hand:
#   ninja -C build-san fuzz_colmap_text
#   build-san/bin/fuzz_colmap_text -max_total_time=3600 CORPUS_DIR tests/fuzz/corpus/fuzz_colmap_text
if(NOT CMAKE_CXX_COMPILER_ID MATCHES Clang)
  return()
endif()

set(TESSERA_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz_* ctest test fuzzes for")
add_custom_target(tessera-fuzzers)

# tessera_add_fuzzer(NAME SOURCES ... LIBS ... [SEEDS DIR]): a libFuzzer executable and its
# ctest test; the seeds default to corpus/NAME.
function(tessera_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SEEDS" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SEEDS)
    set(ARG_SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  # UBSan findings abort (the fuzzer then saves the input) rather than scroll past.
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                                         -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  tessera_project_target(${name})
  add_dependencies(tessera-fuzzers ${name})
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.sh $<TARGET_FILE:${name}>
                   ${ARG_SEEDS} ${CMAKE_BINARY_DIR}/fuzz/${name}
                   ${TESSERA_FUZZ_SECONDS})
  math(EXPR timeout "${TESSERA_FUZZ_SECONDS} + 300")  # the run, then the corpus's load and exit
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

# The package reader's seeds are the format tests' committed fixture.
tessera_add_fuzzer(fuzz_package_reader SOURCES PackageReaderFuzz.cpp LIBS tessera::format PkgConfig::ZSTD
                   SEEDS ${CMAKE_SOURCE_DIR}/tests/format/fixtures)
tessera_add_fuzzer(fuzz_package_roundtrip SOURCES PackageRoundTripFuzz.cpp LIBS tessera::format)
tessera_add_fuzzer(fuzz_colmap_text SOURCES ColmapTextFuzz.cpp LIBS tessera::baker)
tessera_add_fuzzer(fuzz_colmap_binary SOURCES ColmapBinaryFuzz.cpp LIBS tessera::baker)
tessera_add_fuzzer(fuzz_dense_points SOURCES DensePointsFuzz.cpp LIBS tessera::baker)
tessera_add_fuzzer(fuzz_camera_path SOURCES CameraPathFuzz.cpp LIBS tessera::ibr)
tessera_add_fuzzer(fuzz_replay SOURCES ReplayFuzz.cpp LIBS tessera::replay_script)

# The capture import's photo check (baker/pipeline/ImageFile.h): header first, then libjpeg's
# integrity pass and OpenCV's decode.
tessera_add_fuzzer(fuzz_image_file SOURCES ImageFileFuzz.cpp LIBS tessera::baker)
