tessera_add_test(test_ibr
  SOURCES PlaneTest.cpp QuadTest.cpp WarpTest.cpp ViewSelectionTest.cpp ViewCoverageTest.cpp ViewIndexTest.cpp LayerCountTest.cpp BlendWeightsTest.cpp WarpPlausibilityTest.cpp
    RobustnessTest.cpp CameraCheckTest.cpp DepthMeshTest.cpp
  LIBS tessera::ibr)
