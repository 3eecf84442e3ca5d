# renderer: streaming, uploads, the frame's Vulkan passes (layers, blend, hole filling); what
# a frame draws is planned by the frame core (engine/frame).
add_library(tessera_renderer STATIC
  src/ViewLoader.cpp
  src/WarpDispatch.cpp
  src/GpuView.cpp
  src/RendererPipelines.cpp
  src/FrameTargets.cpp
  src/FrameRecorder.cpp
  src/SelectiveRenderer.cpp)
add_library(tessera::renderer ALIAS tessera_renderer)
target_include_directories(tessera_renderer PUBLIC include
  PRIVATE src ${CMAKE_SOURCE_DIR}/shaders)
target_link_libraries(tessera_renderer PUBLIC tessera::frame tessera::vulkan tessera::ibr tessera::format
  PRIVATE tessera::shaders)
tessera_project_target(tessera_renderer)
