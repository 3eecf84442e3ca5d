# The editor: pure logic (label document, overlays, pick, statistics) and, on a tiny baked
# package shared within one process, saving, reloading, the geometric pick, the glTF export
# and tessera-edit under Xvfb: its screenshot, and a replay of real input through the GUI.
tessera_add_test(test_editor_core
  SOURCES LabelDocumentTest.cpp OverlayTest.cpp PickTest.cpp
  LIBS tessera::editor_core)

# The replay script's parser alone (the GUI's player is exercised by test_editor_scene).
tessera_add_test(test_replay_script
  SOURCES ReplayScriptTest.cpp
  LIBS tessera::replay_script)

find_package(TinyGLTF REQUIRED)
pkg_check_modules(EDITOR_TEST_STB REQUIRED IMPORTED_TARGET stb)
tessera_add_test(test_editor_scene WHOLE
  SOURCES EditorSceneTest.cpp EditScreenshotTest.cpp EditReplayTest.cpp
  LIBS tessera::editor_core tessera::baker TinyGLTF::TinyGLTF PkgConfig::EDITOR_TEST_STB)
add_dependencies(test_editor_scene tessera-edit)
