# The bake pipeline: import -> (stages/) superpixels, depth samples, depth synthesis ->
# geometry -> selection -> pack, and the driver that runs them in order.
target_sources(tessera_baker_lib PRIVATE
  Bake.cpp
  CaptureImport.cpp
  DensePoints.cpp
  Geometry.cpp
  GroundTruthReport.cpp
  ImageFile.cpp
  LabelTable.cpp
  Likelihood.cpp
  Pack.cpp
  Selection.cpp
  Undistort.cpp
)

# Photo headers before decoding (libjpeg, PNG IHDR, stb_image) and JPEG integrity (libjpeg):
# see ImageFile.h.
find_package(JPEG REQUIRED)
pkg_check_modules(BAKER_STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(tessera_baker_lib PRIVATE JPEG::JPEG PkgConfig::BAKER_STB)
