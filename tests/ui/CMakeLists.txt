# The UI layer's logic that needs no window (the panel itself is tested by the screenshot
# test in tests/app).
tessera_add_test(test_ui
  SOURCES FrameTimeGraphTest.cpp DynamicResolutionTest.cpp CameraResolutionTest.cpp
  LIBS tessera::ui)
