# ui: Dear ImGui (Debian's libimgui-dev 1.86, whose static library already holds the GLFW
# and Vulkan backends: nothing to compile from /usr/share/doc) with the debug panel and its
# widgets. Windowed programs only; headless rendering never needs it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
add_library(tessera_ui
  src/ImGuiLayer.cpp
  src/FrameTimeGraph.cpp
  src/DynamicResolution.cpp
  src/CameraResolution.cpp
  src/DebugPanel.cpp
)
add_library(tessera::ui ALIAS tessera_ui)
target_include_directories(tessera_ui PUBLIC include)
target_link_libraries(tessera_ui PUBLIC tessera::renderer tessera::vulkan PkgConfig::IMGUI glfw)
tessera_project_target(tessera_ui)
