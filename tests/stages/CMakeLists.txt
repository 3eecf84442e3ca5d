# Tests for the per-view bake stages (see tests/CMakeLists.txt for tessera_add_test).
tessera_add_test(stages_tests
  SOURCES SuperpixelsTest.cpp DepthSamplesTest.cpp DepthSynthesisTest.cpp
  LIBS tessera::baker)

# Times the three stages on a real 1536x1024 image (skips without ../shared); not a ctest.
add_executable(stages_timing StagesTiming.cpp)
target_link_libraries(stages_timing PRIVATE tessera::baker)
tessera_project_target(stages_timing)
target_compile_definitions(stages_timing PRIVATE TESSERA_SHARED_DIR="${TESSERA_SHARED_DIR}")
