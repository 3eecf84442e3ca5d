# renderer: streaming, per-label batches, blending, hole filling.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(tessera_renderer STATIC
  src/RenderMode.cpp
  src/ViewData.cpp
  src/ViewDepthImage.cpp
  src/SeamFill.cpp
  src/ViewLoader.cpp
  src/WarpSolve.cpp
  src/WarpGpuData.cpp
  src/WarpDispatch.cpp
  src/GpuView.cpp
  src/RendererPipelines.cpp
  src/FrameTargets.cpp
  src/FrameRecorder.cpp
  src/SelectiveRenderer.cpp)
add_library(tessera::renderer ALIAS tessera_renderer)
target_include_directories(tessera_renderer PUBLIC include
  PRIVATE src ${CMAKE_SOURCE_DIR}/shaders)
target_link_libraries(tessera_renderer PUBLIC tessera::vulkan tessera::ibr tessera::format
  PRIVATE tessera::shaders PkgConfig::STB TBB::tbb)
tessera_project_target(tessera_renderer)
