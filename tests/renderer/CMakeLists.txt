# Renderer tests: a small synthetic capture baked once per process, rendered headless on
# whatever Vulkan device exists (lavapipe in CI) with the validation layers on. The relabel
# test saves packages with new labels as the editor does (editor_core LabelSave).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB_TEST REQUIRED IMPORTED_TARGET stb)
tessera_add_test(test_renderer WHOLE
  SOURCES ../vulkan/VulkanFixture.cpp RendererTest.cpp RelabelTest.cpp WarpOnDeviceTest.cpp
    ViewDepthImageTest.cpp SeamFillTest.cpp FrameCoreTest.cpp
  LIBS tessera::renderer tessera::baker tessera::vulkan tessera::editor_core PkgConfig::STB_TEST)
# ViewDepthImageTest, SeamFillTest and FrameCoreTest test the frame core (tessera::frame, through the renderer).
