# CPU densification: plane-sweep depth maps (ZNCC), geometric consistency, fusion into
# points with visibility (dense/points.ply + .vis), streaming over the views.
target_sources(tessera_baker_lib PRIVATE
  NeighbourSelection.cpp
  PlaneSweep.cpp
  ConsistencyFilter.cpp
  Fusion.cpp
  DenseCloudWriter.cpp
  DepthAccuracy.cpp
  ErrorHistogram.cpp
  DepthMapFile.cpp
  DensifySchedule.cpp
  ViewStream.cpp
  Densify.cpp
)
