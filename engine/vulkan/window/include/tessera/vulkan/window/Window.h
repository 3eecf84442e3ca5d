#pragma once
// A GLFW window and its Vulkan surface: the only part of the Vulkan layer that needs a
// window system. Headless programs never link it.

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

struct GLFWwindow;

namespace tessera::vk {

struct WindowOptions {
    std::string title = "Tessera";
    int width = 1280;
    int height = 720;
    bool visible = true;
};

// The instance extensions a window surface needs. Initialises GLFW; fails with a message
// that suggests --headless when there is no display.
Result<std::vector<std::string>> windowInstanceExtensions();

// Owns a VkSurfaceKHR (an instance-level object: destroyed at once, after the swapchain
// and device that used it).
class Surface {
public:
    Surface() = default;
    Surface(VkInstance instance, VkSurfaceKHR surface) : m_instance(instance), m_surface(surface) {}
    ~Surface();
    Surface(Surface&& other) noexcept;
    Surface& operator=(Surface&& other) noexcept;
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR get() const { return m_surface; }

private:
    VkInstance m_instance = VK_NULL_HANDLE;
    VkSurfaceKHR m_surface = VK_NULL_HANDLE;
};

class Window {
public:
    static Result<std::unique_ptr<Window>> create(const WindowOptions& options);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    Result<Surface> createSurface(VkInstance instance) const;

    GLFWwindow* handle() const { return m_window; }
    bool shouldClose() const;
    void pollEvents() const;
    // Blocks until an event arrives (used while minimised, so that we do not spin).
    void waitEvents() const;
    // The framebuffer size in pixels; 0x0 while minimised.
    VkExtent2D framebufferExtent() const;
    bool minimised() const;
    // Asks for a new window size (tests, screenshots of a given size).
    void resize(int width, int height) const;
    // True once after the framebuffer size changed.
    bool takeResized();

private:
    Window() = default;
    GLFWwindow* m_window = nullptr;
    bool m_resized = false;
};

}  // namespace tessera::vk
