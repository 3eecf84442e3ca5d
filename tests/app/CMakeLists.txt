# The tessera-view application: camera paths (pure logic), the fly camera and session
# logic, and the program itself, run as a process. fake-view is tessera-view's program over
# a stand-in renderer (tests only), so the program is tested with or without the renderer.
tessera_add_test(test_camera_path
  SOURCES CameraPathTest.cpp
  LIBS tessera::ibr)

tessera_add_test(test_fly_camera
  SOURCES FlyCameraTest.cpp ViewerSessionTest.cpp
  LIBS tessera::viewer)

add_executable(fake-view FakeViewMain.cpp FakeRenderer.cpp)
target_link_libraries(fake-view PRIVATE tessera::viewer)
tessera_project_target(fake-view)
get_target_property(TESSERA_RENDERER_TYPE tessera_renderer TYPE)
if(TESSERA_RENDERER_TYPE STREQUAL "INTERFACE_LIBRARY")
  # The renderer's modeName/modeFromName, until its implementation is merged.
  target_compile_definitions(fake-view PRIVATE TESSERA_TEST_MODE_NAMES)
endif()

tessera_add_test(test_viewer_cli
  SOURCES ViewerCliTest.cpp HeadlessFakeTest.cpp
  LIBS tessera::format tessera::vulkan PkgConfig::STB)
add_dependencies(test_viewer_cli fake-view)
if(TARGET tessera-view)
  add_dependencies(test_viewer_cli tessera-view)
endif()

tessera_add_test(test_viewer_screenshot
  SOURCES ScreenshotTest.cpp
  LIBS tessera::renderer tessera::vulkan PkgConfig::STB)
add_dependencies(test_viewer_screenshot fake-view)
if(TARGET tessera-view)
  add_dependencies(test_viewer_screenshot tessera-view)
endif()

# On a real scene (baked in the test): needs the real tessera-view, so only once the
# renderer is merged. WHOLE: the baked scene is shared by the tests of one process.
if(TARGET tessera-view)
  tessera_add_test(test_viewer_scene WHOLE
    SOURCES ViewerSceneTest.cpp
    LIBS tessera::baker tessera::format PkgConfig::STB)
  add_dependencies(test_viewer_scene tessera-view)
endif()
