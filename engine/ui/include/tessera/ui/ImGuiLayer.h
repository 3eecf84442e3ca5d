#pragma once
// Dear ImGui over a GLFW window and a Vulkan render pass: the context, the GLFW input
// backend and the Vulkan draw backend (Debian's 1.86, which needs a VkRenderPass). One per
// process (ImGui's backends keep global state).

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

struct GLFWwindow;

namespace tessera::vk {
class Device;
}

namespace tessera::ui {

class ImGuiLayer {
public:
    // `pass`: the render pass ImGui draws in (subpass 0); `imageCount`: swapchain images.
    // Uploads the font atlas (blocking, once). `window` may be null (headless output): there
    // is no input then, and the display size comes from setDisplaySize().
    static Result<std::unique_ptr<ImGuiLayer>> create(vk::Device& device, GLFWwindow* window,
                                                      VkRenderPass pass, uint32_t imageCount);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    // Starts a UI frame: build widgets between beginFrame() and render().
    void beginFrame();
    // The same, with `input` run after the backend has read the window's input and before
    // ImGui::NewFrame(): a scripted replay (tessera-edit --replay) sets ImGuiIO's mouse and
    // keys there, so the frame sees them as it would a user's.
    void beginFrame(const std::function<void()>& input);
    // Finishes the UI frame and records its draw commands (inside the render pass).
    void render(VkCommandBuffer cmd);
    // Finishes the UI frame without drawing it. ImGui sizes auto-resized windows in their
    // first frame and shows them from the second: one-shot output (headless) runs a
    // discarded frame first.
    void discardFrame();
    // After a swapchain re-creation.
    void setImageCount(uint32_t imageCount);
    // Without a window: the size of the image the UI is drawn over, and the time per frame.
    void setDisplaySize(uint32_t width, uint32_t height, double frameSeconds);

    // Whether ImGui wants the mouse / keyboard this frame (the camera then ignores them).
    bool wantsMouse() const;
    bool wantsKeyboard() const;

private:
    ImGuiLayer() = default;
    vk::Device* m_device = nullptr;
    vk::Owned<VkDescriptorPool> m_pool;
    bool m_context = false, m_glfw = false, m_vulkan = false;
    float m_width = 1, m_height = 1, m_frameSeconds = 1.0f / 30.0f;
};

}  // namespace tessera::ui
