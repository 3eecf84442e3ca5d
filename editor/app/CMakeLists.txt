# tessera-edit: the GUI over tessera_editor_core, on the viewer's window, presenter and fly
# camera (tessera_viewer) and the public renderer contract.
find_package(CLI11 REQUIRED)
add_executable(tessera-edit
  main.cpp
  src/EditorOptions.cpp
  src/EditorPanels.cpp
  src/EditorState.cpp
  src/EditorWindow.cpp
  src/GpuImages.cpp
  src/Replay.cpp
  src/StateDump.cpp
)
target_include_directories(tessera-edit PRIVATE src)
target_link_libraries(tessera-edit PRIVATE tessera::editor_core tessera::viewer tessera::ui CLI11::CLI11)
target_compile_definitions(tessera-edit PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
tessera_project_target(tessera-edit)
