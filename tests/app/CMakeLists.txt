# The tessera-view application: camera paths (pure logic), the fly camera and session
# logic, and the program itself, run as a process. fake-view is tessera-view's program over
# a stand-in renderer (tests only), so the program is tested with or without the renderer.
tessera_add_test(test_camera_path
  SOURCES CameraPathTest.cpp
  LIBS tessera::ibr)

tessera_add_test(test_fly_camera
  SOURCES FlyCameraTest.cpp ViewerSessionTest.cpp StreamingStatsTest.cpp
  LIBS tessera::viewer tessera::shell)

add_executable(fake-view FakeViewMain.cpp FakeRenderer.cpp)
target_link_libraries(fake-view PRIVATE tessera::viewer)
tessera_project_target(fake-view)

tessera_add_test(test_viewer_cli
  SOURCES ViewerCliTest.cpp HeadlessFakeTest.cpp ../vulkan/VulkanFixture.cpp
  LIBS tessera::format tessera::vulkan PkgConfig::STB)
add_dependencies(test_viewer_cli fake-view tessera-view)

# --eval's logic in-process over the stand-in renderer, with a photo of known error.
tessera_add_test(test_viewer_eval
  SOURCES EvalFakeTest.cpp FakeRenderer.cpp ../vulkan/VulkanFixture.cpp
  LIBS tessera::viewer tessera::eval)

tessera_add_test(test_viewer_screenshot
  SOURCES ScreenshotTest.cpp
  LIBS tessera::renderer tessera::vulkan PkgConfig::STB)
add_dependencies(test_viewer_screenshot fake-view tessera-view)

# On a real scene (baked in the test) with the real renderer. WHOLE: the baked scene is
# shared by the tests of one process.
tessera_add_test(test_viewer_scene WHOLE
  SOURCES ViewerSceneTest.cpp
  LIBS tessera::baker tessera::format PkgConfig::STB)
add_dependencies(test_viewer_scene tessera-view)

# Photos taken through a lens with distortion, synthesised, baked and evaluated by the real
# programs against their pinhole twin; --eval finding the photos of a moved capture.
tessera_add_test(test_viewer_lens WHOLE
  SOURCES LensEvalTest.cpp
  LIBS PkgConfig::STB fmt::fmt)
add_dependencies(test_viewer_lens tessera-view tessera-bake)
