# vulkan: instance, device, RAII owners with deferred deletion, memory, commands, barriers,
# pipelines, render passes, offscreen targets, uploads, readback and timestamps. Headless:
# nothing here needs a window system. The GLFW window and swapchain live in
# tessera_vulkan_window (window/), which only windowed programs link.
find_package(Vulkan REQUIRED)
add_library(tessera_vulkan
  src/Barriers.cpp
  src/Commands.cpp
  src/DeletionQueue.cpp
  src/Device.cpp
  src/Instance.cpp
  src/FrameRing.cpp
  src/FragmentCounter.cpp
  src/GpuTimer.cpp
  src/SlotQueries.cpp
  src/Memory.cpp
  src/OffscreenTarget.cpp
  src/PhysicalDevice.cpp
  src/Pipelines.cpp
  src/RenderPass.cpp
  src/StagingRing.cpp
  src/Transfer.cpp
  src/VulkanCheck.cpp
)
add_library(tessera::vulkan ALIAS tessera_vulkan)
target_include_directories(tessera_vulkan PUBLIC include)
target_link_libraries(tessera_vulkan PUBLIC tessera::core Vulkan::Vulkan tessera::shaders)
tessera_project_target(tessera_vulkan)
add_subdirectory(window)
