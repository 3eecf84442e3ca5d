# tessera-edit: the GUI over tessera_editor_core, on the shell (window, GPU context, presenter,
# fly camera, the shared flags) and the public renderer contract.
find_package(CLI11 REQUIRED)

# The replay script's parser alone (no ImGui, no window), for tessera-edit and its fuzz
# target. It uses GLFW's key codes only, from the header in the system include path.
add_library(tessera_replay_script STATIC src/ReplayScript.cpp)
add_library(tessera::replay_script ALIAS tessera_replay_script)
target_include_directories(tessera_replay_script PUBLIC src)
target_link_libraries(tessera_replay_script PUBLIC tessera::core Eigen3::Eigen
                                            PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
tessera_project_target(tessera_replay_script)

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
target_link_libraries(tessera-edit PRIVATE tessera::replay_script tessera::editor_core tessera::shell
                                           tessera::renderer tessera::ui CLI11::CLI11)
target_compile_definitions(tessera-edit PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
tessera_project_target(tessera-edit)
