#include "tessera/vulkan/window/Window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <mutex>

#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {
namespace {

std::mutex g_glfwMutex;
std::string g_lastGlfwError;

void onGlfwError(int code, const char* description) {
    g_lastGlfwError = fmt::format("{} (GLFW error {:#x})", description ? description : "?", code);
}

// GLFW is initialised once per process and never terminated before exit: windows come and
// go, and re-initialising would lose the platform connection for no gain.
Status initGlfw() {
    std::lock_guard lock(g_glfwMutex);
    static bool initialised = false;
    if (initialised) return {};
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        return makeError(
            "cannot open a window: {}; no display? Use --headless, or install the packages "
            "scripts/setup installs",
            g_lastGlfwError.empty() ? "GLFW failed to initialise" : g_lastGlfwError);
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        return makeError(
            "GLFW finds no Vulkan loader for windows; use --headless, or install the packages "
            "scripts/setup installs");
    }
    initialised = true;
    return {};
}

}  // namespace

Result<std::vector<std::string>> windowInstanceExtensions() {
    TESSERA_CHECK(initGlfw());
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) return makeError("GLFW cannot present with Vulkan here: {}", g_lastGlfwError);
    return std::vector<std::string>(names, names + count);
}

Surface::~Surface() {
    if (m_surface != VK_NULL_HANDLE) vkDestroySurfaceKHR(m_instance, m_surface, nullptr);
}

Surface::Surface(Surface&& other) noexcept
    : m_instance(other.m_instance), m_surface(std::exchange(other.m_surface, VK_NULL_HANDLE)) {}

Surface& Surface::operator=(Surface&& other) noexcept {
    if (this != &other) {
        if (m_surface != VK_NULL_HANDLE) vkDestroySurfaceKHR(m_instance, m_surface, nullptr);
        m_instance = other.m_instance;
        m_surface = std::exchange(other.m_surface, VK_NULL_HANDLE);
    }
    return *this;
}

Result<std::unique_ptr<Window>> Window::create(const WindowOptions& options) {
    TESSERA_CHECK(initGlfw());
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    std::unique_ptr<Window> window(new Window());
    window->m_window =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window->m_window)
        return makeError("cannot create a {}x{} window: {}", options.width, options.height,
                         g_lastGlfwError);
    glfwSetWindowUserPointer(window->m_window, window.get());
    glfwSetFramebufferSizeCallback(window->m_window, [](GLFWwindow* w, int, int) {
        static_cast<Window*>(glfwGetWindowUserPointer(w))->m_resized = true;
    });
    return window;
}

Window::~Window() {
    if (m_window) glfwDestroyWindow(m_window);
}

Result<Surface> Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(glfwCreateWindowSurface, instance, m_window, nullptr, &surface);
    return Surface(instance, surface);
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(m_window);
}
void Window::pollEvents() const {
    glfwPollEvents();
}
void Window::waitEvents() const {
    glfwWaitEvents();
}

VkExtent2D Window::framebufferExtent() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(m_window, &width, &height);
    return {static_cast<uint32_t>(std::max(width, 0)), static_cast<uint32_t>(std::max(height, 0))};
}

bool Window::minimised() const {
    const VkExtent2D extent = framebufferExtent();
    return extent.width == 0 || extent.height == 0 || glfwGetWindowAttrib(m_window, GLFW_ICONIFIED);
}

void Window::resize(int width, int height) const {
    glfwSetWindowSize(m_window, width, height);
}

bool Window::takeResized() {
    return std::exchange(m_resized, false);
}

}  // namespace tessera::vk
