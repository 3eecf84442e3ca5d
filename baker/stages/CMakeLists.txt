# The per-view stages 2-6 of the bake: superpixels, depth samples, depth synthesis,
# geometry (the superpixels' rendering methods fitted) and selection (the label of each
# superpixel, scored against the nearest views).
tessera_baker_library(stages
  DepthSamples.cpp
  DepthSynthesis.cpp
  Geometry.cpp
  JitteredGrid.cpp
  Likelihood.cpp
  Selection.cpp
  SourceSearch.cpp
  Superpixels.cpp
)
target_link_libraries(tessera_baker_stages
  PUBLIC tessera::baker_import tessera::core tessera::ibr Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE TBB::tbb)
