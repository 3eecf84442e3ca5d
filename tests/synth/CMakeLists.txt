# Tests for synth (see tests/CMakeLists.txt for tessera_add_test).
tessera_add_test(tessera_synth_tests
  SOURCES SynthCaptureTest.cpp SynthRecipeTest.cpp SynthColmapAnalyzerTest.cpp LongStreetTest.cpp
    ModelStreamTest.cpp
  LIBS tessera::baker)
# The analyzer test runs the real tessera-bake binary.
add_dependencies(tessera_synth_tests tessera-bake)
