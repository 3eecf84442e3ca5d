# export: a view's geometry as glTF (tessera-bake export-gltf and tessera-edit's Export glTF).
# On format and ibr only: no Vulkan, no OpenCV.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EXPORT_STB REQUIRED IMPORTED_TARGET stb)
find_package(TinyGLTF REQUIRED)

add_library(tessera_export
  src/GltfExport.cpp
)
add_library(tessera::export ALIAS tessera_export)
target_include_directories(tessera_export PUBLIC include)
target_link_libraries(tessera_export PUBLIC tessera::format tessera::ibr tessera::core
                                     PRIVATE PkgConfig::EXPORT_STB TinyGLTF::TinyGLTF)
tessera_project_target(tessera_export)
