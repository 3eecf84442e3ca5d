#include "tessera/ui/ImGuiLayer.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <array>

#include "tessera/core/Log.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::ui {
namespace {

// ImGui's backend reports Vulkan failures through this hook; it cannot return them, so
// they are logged (the frame's own calls still check their results).
void checkImGuiVkResult(VkResult result) {
    if (result != VK_SUCCESS) logError("ImGui Vulkan backend: VkResult {}", static_cast<int>(result));
}

}  // namespace

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(vk::Device& device, GLFWwindow* window,
                                                       VkRenderPass pass, uint32_t imageCount) {
    std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer());
    layer->m_device = &device;

    // The backend frees its font descriptor set itself: the pool allows freeing sets.
    const std::array<VkDescriptorPoolSize, 1> sizes{
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 16;
    poolInfo.poolSizeCount = static_cast<uint32_t>(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateDescriptorPool, device.handle(), &poolInfo, nullptr, &pool);
    layer->m_pool = vk::Owned<VkDescriptorPool>(device, pool, "imgui descriptor pool");

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    layer->m_context = true;
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();

    if (window) {
        if (!ImGui_ImplGlfw_InitForVulkan(window, /*install_callbacks=*/true))
            return makeError("ImGui: the GLFW backend failed to initialise");
        layer->m_glfw = true;
    }

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = device.instance();
    info.PhysicalDevice = device.physical();
    info.Device = device.handle();
    info.QueueFamily = device.queueFamily();
    info.Queue = device.queue();
    info.DescriptorPool = layer->m_pool.get();
    info.Subpass = 0;
    info.MinImageCount = std::max(2u, imageCount);
    info.ImageCount = std::max(2u, imageCount);
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImGuiVkResult;
    if (!ImGui_ImplVulkan_Init(&info, pass))
        return makeError("ImGui: the Vulkan backend failed to initialise");
    layer->m_vulkan = true;

    TESSERA_CHECK(vk::submitOnce(device, [](VkCommandBuffer cmd) -> Status {
        if (!ImGui_ImplVulkan_CreateFontsTexture(cmd))
            return makeError("ImGui: could not record the font atlas upload");
        return {};
    }));
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    return layer;
}

ImGuiLayer::~ImGuiLayer() {
    // The backend destroys its pipeline and buffers at once: nothing may still use them.
    if (m_device) (void)m_device->waitIdle();
    if (m_vulkan) ImGui_ImplVulkan_Shutdown();
    if (m_glfw) ImGui_ImplGlfw_Shutdown();
    if (m_context) ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame() { beginFrame({}); }

void ImGuiLayer::beginFrame(const std::function<void()>& input) {
    ImGui_ImplVulkan_NewFrame();
    if (m_glfw) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(m_width, m_height);
        io.DeltaTime = m_frameSeconds;
    }
    if (input) input();
    ImGui::NewFrame();
}

void ImGuiLayer::render(VkCommandBuffer cmd) {
    ImGui::Render();
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

void ImGuiLayer::discardFrame() { ImGui::EndFrame(); }

void ImGuiLayer::setImageCount(uint32_t imageCount) {
    ImGui_ImplVulkan_SetMinImageCount(std::max(2u, imageCount));
}

void ImGuiLayer::setDisplaySize(uint32_t width, uint32_t height, double frameSeconds) {
    m_width = float(std::max(1u, width));
    m_height = float(std::max(1u, height));
    m_frameSeconds = frameSeconds > 0 ? float(frameSeconds) : 1.0f / 30.0f;
}

bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace tessera::ui
