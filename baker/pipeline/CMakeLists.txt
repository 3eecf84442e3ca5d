# The bake pipeline: import -> (stages/) superpixels, depth samples, depth synthesis ->
# geometry -> selection -> pack, and the driver that runs them in order.
target_sources(tessera_baker_lib PRIVATE
  Bake.cpp
  CaptureImport.cpp
  DensePoints.cpp
  Geometry.cpp
  GroundTruthReport.cpp
  LabelTable.cpp
  Likelihood.cpp
  Pack.cpp
  Selection.cpp
  Undistort.cpp
)
