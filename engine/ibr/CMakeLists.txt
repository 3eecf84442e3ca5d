# ibr: cameras, planes and quads, the shape-preserving warp solver, view selection and
# blending weights. Shared by the baker and the runtime: no Vulkan, no OpenCV.
add_library(tessera_ibr
  src/Camera.cpp
  src/CameraCheck.cpp
  src/Plane.cpp
  src/Quad.cpp
  src/WarpMesh.cpp
  src/WarpSystem.cpp
  src/WarpPlausibility.cpp
  src/DepthMesh.cpp
  src/ViewSelection.cpp
  src/ViewIndex.cpp
  src/LayerCount.cpp
  src/ViewCoverage.cpp
  src/BlendWeights.cpp
  src/CameraPath.cpp
  src/PackageCamera.cpp
  src/Lens.cpp
)
add_library(tessera::ibr ALIAS tessera_ibr)
target_include_directories(tessera_ibr PUBLIC include)
target_link_libraries(tessera_ibr PUBLIC tessera::core tessera::format Eigen3::Eigen)
# nanoflann: the k-d tree behind ViewIndex (header-only; private: no header of ours names it).
target_link_libraries(tessera_ibr PRIVATE nanoflann::nanoflann)
tessera_project_target(tessera_ibr)
