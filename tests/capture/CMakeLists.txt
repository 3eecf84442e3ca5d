tessera_add_test(test_capture
  SOURCES ColmapStagesTest.cpp CaptureTest.cpp VideoCaptureTest.cpp
  LIBS tessera::baker)
add_dependencies(test_capture tessera-bake)
