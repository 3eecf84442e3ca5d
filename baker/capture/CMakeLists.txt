# Photos -> calibrated capture by driving the COLMAP command-line tool (CPU).
tessera_baker_library(capture
  CaptureRun.cpp
  ColmapStages.cpp
  ExifFocal.cpp
  PhotoSet.cpp
  Subprocess.cpp
  VideoFrames.cpp
)
target_link_libraries(tessera_baker_capture
  PUBLIC tessera::core
  PRIVATE tessera::baker_colmap tessera::baker_import ${OpenCV_LIBS} TBB::tbb PkgConfig::EXIF)
