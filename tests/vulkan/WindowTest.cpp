// The windowed part: without a display, a clear error that suggests --headless; with one
// (e.g. under xvfb-run), a swapchain that presents cleared frames and survives a resize,
// under the validation layers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "VulkanFixture.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/FrameRing.h"
#include "tessera/vulkan/OffscreenTarget.h"
#include "tessera/vulkan/window/Swapchain.h"
#include "tessera/vulkan/window/Window.h"

namespace tessera::vk {
namespace {

bool hasDisplay() {
    return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
}

TEST(Window, WithoutDisplayFailsWithAClearMessage) {
    if (hasDisplay()) GTEST_SKIP() << "a display is available";
    auto window = Window::create({});
    ASSERT_FALSE(window.ok());
    EXPECT_NE(window.error().message.find("--headless"), std::string::npos)
        << window.error().message;
    std::cout << "error shown to users: " << window.error().message << "\n";
}

TEST(Window, SwapchainPresentsAndSurvivesResize) {
    if (!hasDisplay()) GTEST_SKIP() << "no display (run under xvfb-run to test windows)";
    const std::string reason = test::vulkanUnavailableReason();
    if (!reason.empty()) GTEST_SKIP() << "no Vulkan here: " << reason;

    auto extensions = windowInstanceExtensions();
    ASSERT_TRUE(extensions.ok()) << extensions.error().message;
    InstanceOptions options;
    options.validation = Validation::Require;
    options.synchronizationValidation = true;
    options.extensions = *extensions;
    auto instance = Instance::create(options);
    ASSERT_TRUE(instance.ok()) << instance.error().message;
    {
        WindowOptions windowOptions;
        windowOptions.width = 160;
        windowOptions.height = 120;
        windowOptions.visible = false;
        auto window = Window::create(windowOptions);
        ASSERT_TRUE(window.ok()) << window.error().message;
        auto surface = (*window)->createSurface(instance->handle());
        ASSERT_TRUE(surface.ok()) << surface.error().message;
        {
            DeviceOptions deviceOptions;
            deviceOptions.surface = surface->get();
            auto device = Device::create(*instance, deviceOptions);
            ASSERT_TRUE(device.ok()) << device.error().message;
            Device& d = **device;
            auto swapchain =
                Swapchain::create(d, surface->get(), (*window)->framebufferExtent(), {});
            ASSERT_TRUE(swapchain.ok()) << swapchain.error().message;
            auto frames = FrameRing::create(d);
            ASSERT_TRUE(frames.ok());
            std::vector<Owned<VkSemaphore>> acquired;
            for (uint32_t i = 0; i < frames->framesInFlight(); ++i)
                acquired.push_back(std::move(createSemaphore(d, "acquired").value()));

            int presented = 0;
            for (int i = 0; i < 8; ++i) {
                if (i == 4) (*window)->resize(200, 90);
                (*window)->pollEvents();
                auto frame = frames->begin();
                ASSERT_TRUE(frame.ok());
                auto image = swapchain->acquire(acquired[frame->slot].get());
                ASSERT_TRUE(image.ok()) << image.error().message;
                bool recreate = !image->has_value() || (*window)->takeResized();
                if (image->has_value()) {
                    const uint32_t index = **image;
                    VkClearValue clear{};
                    clear.color = {{0.1f, 0.2f, 0.3f, 1.0f}};
                    VkRenderPassBeginInfo begin{};
                    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
                    begin.renderPass = swapchain->renderPass();
                    begin.framebuffer = swapchain->framebuffer(index);
                    begin.renderArea = {{0, 0}, swapchain->extent()};
                    begin.clearValueCount = 1;
                    begin.pClearValues = &clear;
                    vkCmdBeginRenderPass(frame->cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
                    vkCmdEndRenderPass(frame->cmd);
                    const VkSemaphore wait[] = {acquired[frame->slot].get()};
                    const VkPipelineStageFlags stages[] = {
                        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT};
                    const VkSemaphore signal[] = {swapchain->renderFinished(index)};
                    ASSERT_TRUE(frames->submit(wait, stages, signal).ok());
                    auto shown = swapchain->present(index);
                    ASSERT_TRUE(shown.ok()) << shown.error().message;
                    presented++;
                    recreate = recreate || !*shown;
                } else {
                    ASSERT_TRUE(frames->submit().ok());  // keeps the slot's fence cycling
                }
                if (recreate && !(*window)->minimised()) {
                    ASSERT_TRUE(frames->waitAll().ok());
                    ASSERT_TRUE(swapchain->recreate((*window)->framebufferExtent()).ok());
                }
            }
            EXPECT_GE(presented, 6);
            // The resize reached the swapchain (re-created for the new framebuffer size).
            EXPECT_EQ(swapchain->extent().width, (*window)->framebufferExtent().width);
            EXPECT_EQ(swapchain->extent().width, 200u);
            EXPECT_EQ(swapchain->extent().height, 90u);
            ASSERT_TRUE(frames->waitAll().ok());
            ASSERT_TRUE(d.waitIdle().ok());
        }
    }
    EXPECT_EQ(instance->validationLog().errorCount(), 0u);
    EXPECT_EQ(instance->validationLog().warningCount(), 0u);
    for (const auto& message : instance->validationLog().messages())
        ADD_FAILURE() << "validation: " << message;
}

}  // namespace
}  // namespace tessera::vk
