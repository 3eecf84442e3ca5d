# Tests for colmap (see tests/CMakeLists.txt for tessera_add_test).
tessera_add_test(test_colmap
  SOURCES ColmapRoundTripTest.cpp ColmapErrorTest.cpp CameraModelsTest.cpp ColmapDatasetTest.cpp CaptureInfoTest.cpp
  LIBS tessera::baker)
