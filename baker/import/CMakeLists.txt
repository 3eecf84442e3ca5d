# Stage 1 of the bake: a capture folder (COLMAP model, photos, optional dense points) read
# into views with cameras, undistorted images and point observations, held on disk where
# memory is bounded; and the helpers the later stages and densify share (nearest views,
# sorted point ids, the default memory budget).

# Photo headers before decoding and JPEG integrity, by libjpeg: see ImageFile.h.
find_package(JPEG REQUIRED)

tessera_baker_library(import
  CaptureImport.cpp
  DensePoints.cpp
  DenseVisibility.cpp
  ImageFile.cpp
  MemoryBudget.cpp
  NearestViews.cpp
  ObservationStore.cpp
  PointObservation.cpp
  Undistort.cpp
)
target_link_libraries(tessera_baker_import
  PUBLIC tessera::baker_colmap tessera::core tessera::ibr Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE TBB::tbb JPEG::JPEG)
