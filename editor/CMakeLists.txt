# editor: tessera-edit, built on engine/. The label editing, overlays, picking, statistics,
# saving are a pure library (tessera_editor_core, no Vulkan) that the tests use; the glTF
# export it offers is engine/export's (shared with tessera-bake). The GUI sits on top in app/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EDITOR_STB REQUIRED IMPORTED_TARGET stb)

add_library(tessera_editor_core
  core/src/EditorScene.cpp
  core/src/LabelDocument.cpp
  core/src/LabelSave.cpp
  core/src/LabelShares.cpp
  core/src/Overlay.cpp
  core/src/Pick.cpp
)
add_library(tessera::editor_core ALIAS tessera_editor_core)
target_include_directories(tessera_editor_core PUBLIC core/include)
target_link_libraries(tessera_editor_core PUBLIC tessera::format tessera::ibr tessera::export tessera::core
                                          PRIVATE PkgConfig::EDITOR_STB)
tessera_project_target(tessera_editor_core)

add_subdirectory(app)
