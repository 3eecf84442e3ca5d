# frame: Vulkan-free frame planning, shared by the Vulkan renderer and the web player (built
# to WebAssembly by emscripten): the render settings, a view decoded for drawing (its quad
# records, per-label batches, label and depth images), the CPU SWARP solve, the held-out
# cameras, the frame's view choice and its uniforms. No Vulkan headers; threads optional.
find_package(PkgConfig REQUIRED)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
# TBB runs the seam fill and the CPU warp solve on worker threads; without it (emscripten)
# they run on the calling thread, with the same results.
if(EMSCRIPTEN)
  set(_tessera_frame_tbb OFF)
else()
  set(_tessera_frame_tbb ON)
endif()
option(TESSERA_FRAME_TBB "Run the frame core's loops on TBB worker threads" ${_tessera_frame_tbb})
add_library(tessera_frame STATIC
  src/RenderMode.cpp
  src/TestCamera.cpp
  src/ViewData.cpp
  src/ViewDepthImage.cpp
  src/SeamFill.cpp
  src/WarpSolve.cpp
  src/WarpGpuData.cpp
  src/ViewChooser.cpp
  src/FrameUniforms.cpp)
add_library(tessera::frame ALIAS tessera_frame)
# shaders/SharedTypes.h: the records the shaders read, named in the public headers.
target_include_directories(tessera_frame PUBLIC include ${CMAKE_SOURCE_DIR}/shaders PRIVATE src)
target_link_libraries(tessera_frame PUBLIC tessera::ibr tessera::format tessera::core Eigen3::Eigen
                                    PRIVATE PkgConfig::STB fmt::fmt nlohmann_json::nlohmann_json)
if(TESSERA_FRAME_TBB)
  target_link_libraries(tessera_frame PRIVATE TBB::tbb)
  target_compile_definitions(tessera_frame PRIVATE TESSERA_FRAME_TBB=1)
endif()
tessera_project_target(tessera_frame)
