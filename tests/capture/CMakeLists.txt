tessera_add_test(test_capture
  SOURCES ColmapStagesTest.cpp CaptureTest.cpp
  LIBS tessera::baker)
