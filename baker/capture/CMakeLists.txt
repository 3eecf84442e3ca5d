# Photos -> calibrated capture by driving the COLMAP command-line tool (CPU).
target_sources(tessera_baker_lib PRIVATE
  Subprocess.cpp
  ExifFocal.cpp
  PhotoSet.cpp
  VideoFrames.cpp
  ColmapStages.cpp
  CaptureRun.cpp
)
