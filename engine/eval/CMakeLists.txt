# eval: image quality metrics (PSNR, SSIM), timing statistics, the --eval and --bench
# results and their JSON, and the report (plots, image sheets, index.html) drawn on the
# CPU. Pure code on core: no Vulkan, no OpenCV (tests/eval checks it against OpenCV).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(tessera_eval
  src/BenchResults.cpp
  src/Canvas.cpp
  src/EvalResults.cpp
  src/HtmlReport.cpp
  src/Image.cpp
  src/ImageMetrics.cpp
  src/ImageSheet.cpp
  src/Plot.cpp
  src/Statistics.cpp
)
add_library(tessera::eval ALIAS tessera_eval)
target_include_directories(tessera_eval PUBLIC include)
target_link_libraries(tessera_eval PUBLIC tessera::core nlohmann_json::nlohmann_json PRIVATE PkgConfig::STB)
tessera_project_target(tessera_eval)
