tessera_add_test(test_pipeline
  SOURCES LikelihoodTest.cpp ImportTest.cpp HostileCaptureTest.cpp BakeCommandTest.cpp BoundedBakeTest.cpp
          ObservationStoreTest.cpp
          BakeScheduleTest.cpp ExposureTest.cpp SuperpixelScaleTest.cpp
  LIBS tessera::baker)
add_dependencies(test_pipeline tessera-bake)
tessera_add_test(test_bake WHOLE
  SOURCES BakeSyntheticTest.cpp DatasetBakeTest.cpp
  LIBS tessera::baker)
