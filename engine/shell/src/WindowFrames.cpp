#include "tessera/shell/WindowFrames.h"

#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/window/Window.h"

namespace tessera::shell {

Result<std::unique_ptr<WindowFrames>> WindowFrames::create(WindowedGpu& gpu) {
    vk::Device& device = *gpu.device;
    auto w = std::make_unique<WindowFrames>();
    w->m_gpu = &gpu;
    TESSERA_TRY(auto swapchain, vk::Swapchain::create(device, gpu.surface->get(),
                                                      gpu.window->framebufferExtent(), {}));
    w->m_swapchain.emplace(std::move(swapchain));
    TESSERA_TRY(auto frames, vk::FrameRing::create(device));
    w->m_frames.emplace(std::move(frames));
    for (uint32_t i = 0; i < w->m_frames->framesInFlight(); ++i) {
        TESSERA_TRY(auto semaphore, vk::createSemaphore(device, "image acquired"));
        w->m_acquired.push_back(std::move(semaphore));
    }
    TESSERA_TRY(auto presenter, FramePresenter::create(device, *w->m_swapchain));
    w->m_presenter.emplace(std::move(presenter));
    TESSERA_TRY(w->m_ui, ui::ImGuiLayer::create(device, gpu.window->handle(),
                                                w->m_presenter->renderPass(),
                                                w->m_swapchain->imageCount()));
    return w;
}

Result<WindowFrame> WindowFrames::begin() {
    WindowFrame f;
    TESSERA_TRY(const vk::Frame ringFrame, m_frames->begin());
    f.cmd = ringFrame.cmd;
    f.slot = ringFrame.slot;
    TESSERA_TRY(f.image, m_swapchain->acquire(m_acquired[f.slot].get()));
    f.extent = m_swapchain->extent();
    f.recreate = !f.image.has_value() || m_gpu->window->takeResized();
    return f;
}

void WindowFrames::recordPresent(const WindowFrame& f, VkImage source, VkExtent2D sourceExtent) {
    m_presenter->beginFrame(f.cmd, *m_swapchain, *f.image, source, sourceExtent);
    m_ui->render(f.cmd);
    m_presenter->endFrame(f.cmd);
}

Status WindowFrames::recordScreenshot(const WindowFrame& f) {
    return m_presenter->recordScreenshot(f.cmd, *m_swapchain, *f.image);
}

Status WindowFrames::submit(WindowFrame& f) {
    if (f.image) {
        const VkSemaphore wait[] = {m_acquired[f.slot].get()};
        const VkPipelineStageFlags stages[] = {VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                               VK_PIPELINE_STAGE_TRANSFER_BIT};
        const VkSemaphore signal[] = {m_swapchain->renderFinished(*f.image)};
        TESSERA_CHECK(m_frames->submit(wait, stages, signal));
        TESSERA_TRY(const bool shown, m_swapchain->present(*f.image));
        f.recreate = f.recreate || !shown;
    } else {
        TESSERA_CHECK(m_frames->submit());  // keeps the slot's fence cycling
    }
    return {};
}

Status WindowFrames::recreateIfNeeded(const WindowFrame& f) {
    if (f.recreate && !m_gpu->window->minimised()) {
        TESSERA_CHECK(m_frames->waitAll());
        TESSERA_CHECK(m_swapchain->recreate(m_gpu->window->framebufferExtent()));
        TESSERA_CHECK(m_presenter->rebuild(*m_swapchain));
        m_ui->setImageCount(m_swapchain->imageCount());
    }
    return {};
}

}  // namespace tessera::shell
