# vulkan: instance, device, RAII owners, memory, swapchain and offscreen targets.
# (Filled in by the runtime issue; present now so the layering is visible.)
find_package(Vulkan REQUIRED)
add_library(tessera_vulkan src/VulkanCheck.cpp)
add_library(tessera::vulkan ALIAS tessera_vulkan)
target_include_directories(tessera_vulkan PUBLIC include)
target_link_libraries(tessera_vulkan PUBLIC tessera::core Vulkan::Vulkan tessera::shaders)
tessera_project_target(tessera_vulkan)
