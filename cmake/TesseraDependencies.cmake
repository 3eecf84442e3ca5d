# Every dependency comes from a Debian 12 package (scripts/setup installs them), found by
# find_package or pkg-config. Nothing is vendored or downloaded.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(draco REQUIRED)
find_package(nanoflann REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# Debian's draco config exports `draco::draco` on some versions and `draco` on others.
if(TARGET draco::draco)
  set(TESSERA_DRACO_TARGET draco::draco)
elseif(TARGET draco)
  set(TESSERA_DRACO_TARGET draco)
else()
  set(TESSERA_DRACO_TARGET ${DRACO_LIBRARIES})
endif()

# For the baker only (engine/ never links them): OpenCV, and EXIF focal lengths of photos for
# `tessera-bake capture`.
if(TESSERA_BUILD_BAKER)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ximgproc quality calib3d)
  pkg_check_modules(EXIF REQUIRED IMPORTED_TARGET libexif)
endif()

if(TESSERA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TESSERA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

find_program(GLSLC glslc REQUIRED)
find_program(SPIRV_VAL spirv-val)
