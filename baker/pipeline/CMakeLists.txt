# The bake pipeline: import -> (stages/) superpixels, depth samples, depth synthesis ->
# geometry -> selection -> pack, and the driver that runs them in order.
target_sources(tessera_baker_lib PRIVATE
  Bake.cpp
  BakeSchedule.cpp
  CaptureImport.cpp
  DensePoints.cpp
  DenseVisibility.cpp
  Exposure.cpp
  Geometry.cpp
  GroundTruthReport.cpp
  ImageFile.cpp
  ObservationStore.cpp
  LabelTable.cpp
  Likelihood.cpp
  Merge.cpp
  Pack.cpp
  PackStream.cpp
  Selection.cpp
  Shard.cpp
  SpatialOrder.cpp
  Undistort.cpp
  ViewWork.cpp
)

# Photo headers before decoding and JPEG integrity, by libjpeg: see ImageFile.h.
find_package(JPEG REQUIRED)
target_link_libraries(tessera_baker_lib PRIVATE JPEG::JPEG)
