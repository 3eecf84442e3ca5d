# shell: what tessera-view and tessera-edit both run on: the Vulkan instance and device, the
# window with its frame loop and presenter, the fly camera, PNG and MP4 output, the --size
# parser and the command-line flags both programs take.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
find_package(CLI11 REQUIRED)
add_library(tessera_shell
  src/FlyCamera.cpp
  src/FramePresenter.cpp
  src/GpuContext.cpp
  src/ImageOutput.cpp
  src/SharedFlags.cpp
  src/SizeOption.cpp
  src/WindowFrames.cpp
  src/WindowedGpu.cpp
)
add_library(tessera::shell ALIAS tessera_shell)
target_include_directories(tessera_shell PUBLIC include)
target_link_libraries(tessera_shell PUBLIC tessera::ui tessera::vulkan_window tessera::ibr tessera::core CLI11::CLI11
                                    PRIVATE PkgConfig::STB)
tessera_project_target(tessera_shell)
