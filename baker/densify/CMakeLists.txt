# CPU densification: plane-sweep depth maps (ZNCC), geometric consistency, fusion into
# points with visibility (dense/points.ply + .vis), streaming over the views.
tessera_baker_library(densify
  ConsistencyFilter.cpp
  DenseCloudWriter.cpp
  Densify.cpp
  DensifySchedule.cpp
  DepthAccuracy.cpp
  DepthMapFile.cpp
  ErrorHistogram.cpp
  Fusion.cpp
  NeighbourSelection.cpp
  PlaneSweep.cpp
  ViewStream.cpp
)
target_link_libraries(tessera_baker_densify
  PUBLIC tessera::baker_shard tessera::core tessera::ibr Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE tessera::baker_import TBB::tbb)
