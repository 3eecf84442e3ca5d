# app: tessera-view, on the shell (window, GPU context, presenter, fly camera, the shared
# flags). The program's logic is a library (tessera_viewer) so that tests can run it
# in-process with a stand-in renderer; main.cpp only hands it Renderer::open. Its public
# headers (include/) are what the tests drive: the entry point, the session logic and the
# streaming statistics.
find_package(CLI11 REQUIRED)
find_package(glfw3 REQUIRED)
add_library(tessera_viewer
  src/Bench.cpp
  src/Eval.cpp
  src/LensResample.cpp
  src/EvalReport.cpp
  src/Headless.cpp
  src/HeadlessPanel.cpp
  src/ImageInput.cpp
  src/SceneCameras.cpp
  src/StreamingStats.cpp
  src/ViewerGpu.cpp
  src/ViewerMain.cpp
  src/ViewerOptions.cpp
  src/ViewerSession.cpp
  src/WindowedViewer.cpp
)
add_library(tessera::viewer ALIAS tessera_viewer)
target_include_directories(tessera_viewer PUBLIC include PRIVATE src)
target_link_libraries(tessera_viewer PUBLIC tessera::shell tessera::ui tessera::renderer tessera::ibr
  PRIVATE tessera::format tessera::eval CLI11::CLI11 PkgConfig::STB glfw)
target_compile_definitions(tessera_viewer PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
tessera_project_target(tessera_viewer)

add_executable(tessera-view main.cpp)
target_link_libraries(tessera-view PRIVATE tessera::viewer)
tessera_project_target(tessera-view)
