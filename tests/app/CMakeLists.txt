# The tessera-view application: camera paths (pure logic) and the program's command line.
tessera_add_test(test_camera_path
  SOURCES CameraPathTest.cpp
  LIBS tessera::ibr)
