# The windowed part of the Vulkan layer: a GLFW window, its surface and swapchain. Only
# windowed programs link it; headless rendering never needs a display.
find_package(glfw3 REQUIRED)
add_library(tessera_vulkan_window src/Window.cpp src/Swapchain.cpp)
add_library(tessera::vulkan_window ALIAS tessera_vulkan_window)
target_include_directories(tessera_vulkan_window PUBLIC include)
target_link_libraries(tessera_vulkan_window PUBLIC tessera::vulkan PRIVATE glfw)
tessera_project_target(tessera_vulkan_window)
