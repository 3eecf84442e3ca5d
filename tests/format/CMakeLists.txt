tessera_add_test(test_format
  SOURCES PackageRoundTripTest.cpp PackageCorruptionTest.cpp PackageVerifyTest.cpp FixtureTest.cpp
          PackageStreamTest.cpp ViewExposureTest.cpp SparseReaderTest.cpp ZstdFrameTest.cpp
  LIBS tessera::format PkgConfig::ZSTD)

tessera_add_test(test_format_info
  SOURCES InfoCommandTest.cpp
  LIBS tessera::format)
add_dependencies(test_format_info tessera-bake)

# The generator of the committed v1.0 fixture (not a test; run by hand for a new version).
add_executable(tessera_make_format_fixture MakeFixture.cpp)
target_link_libraries(tessera_make_format_fixture PRIVATE tessera::format)
tessera_project_target(tessera_make_format_fixture)
