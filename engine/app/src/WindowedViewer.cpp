#include "WindowedViewer.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>

#include "ViewerGpu.h"
#include "tessera/app/ViewerSession.h"
#include "tessera/core/Log.h"
#include "tessera/core/ThreadClock.h"
#include "tessera/shell/ImageOutput.h"
#include "tessera/shell/SizeOption.h"
#include "tessera/shell/WindowFrames.h"
#include "tessera/shell/WindowedGpu.h"
#include "tessera/ui/CameraResolution.h"
#include "tessera/ui/DebugPanel.h"
#include "tessera/ui/FrameTimeGraph.h"
#include "tessera/ui/ImGuiLayer.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/VulkanCheck.h"
#include "tessera/vulkan/window/Window.h"

namespace tessera::app {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Keys that act once per press (edge-triggered).
struct KeyEdges {
    bool previous[GLFW_KEY_LAST + 1] = {};
    bool pressed(GLFWwindow* w, int key) {
        const bool down = glfwGetKey(w, key) == GLFW_PRESS;
        const bool edge = down && !previous[key];
        previous[key] = down;
        return edge;
    }
};

struct MouseLook {
    bool active = false;
    double x = 0, y = 0;
};

shell::FlyInput readInput(GLFWwindow* w, const ui::ImGuiLayer& ui, MouseLook& look) {
    shell::FlyInput in;
    const auto held = [w](int key) { return glfwGetKey(w, key) == GLFW_PRESS ? 1.0 : 0.0; };
    if (!ui.wantsKeyboard()) {
        in.forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
        in.right = held(GLFW_KEY_D) - held(GLFW_KEY_A);
        in.up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
        in.fast = held(GLFW_KEY_LEFT_SHIFT) > 0;
    }
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    if (right && look.active) {
        in.yawPixels = x - look.x;
        in.pitchPixels = y - look.y;
    }
    look.active = right && (look.active || !ui.wantsMouse());
    look.x = x;
    look.y = y;
    if (!ui.wantsMouse()) in.wheel = ImGui::GetIO().MouseWheel;
    return in;
}

// Everything that lives on the device, destroyed before it.
struct DeviceObjects {
    std::unique_ptr<renderer::Renderer> renderer;
    std::unique_ptr<shell::WindowFrames> window;
};

Status canReadBack(const vk::Device& device, VkSurfaceKHR surface) {
    VkSurfaceCapabilitiesKHR caps{};
    TESSERA_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR, device.physical(), surface, &caps);
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
        return makeError("this window system cannot copy swapchain images (no TRANSFER_SRC): "
                         "use --headless to save frames");
    return {};
}

Status loop(const ViewerOptions& o, shell::WindowedGpu& run, DeviceObjects& d) {
    vk::Device& device = *run.device;
    renderer::RenderSettings settings = o.renderSettings();
    TESSERA_TRY(settings.mode, renderer::modeFromName(o.mode));
    settings.labelTint = o.labelTint;
    settings.fillHoles = !o.noFill;
    ViewerSession session(*d.renderer, settings);
    ui::FrameTimeGraph frameTimes;
    KeyEdges keys;
    MouseLook look;
    bool showPanel = true;
    double uiMs = 0;
    double hostMs = -1;  // the previous frame's render-thread CPU time
    const bool screenshot = !o.screenshot.empty();
    if (screenshot) {
        TESSERA_CHECK(canReadBack(device, run.surface->get()));
        // A screenshot shows the scene, not a half-streamed frame: wait for its views once.
        TESSERA_CHECK(d.renderer->waitForViews(session.camera(int(d.window->extent().width),
                                                              int(d.window->extent().height))));
    }
    // A screenshot is of the full-size picture.
    ui::CameraResolution resolution(o.shared.targetFps, o.shared.dynamicResolution && !screenshot);
    double lastFrameMs = -1;
    int framesDone = 0;
    auto last = Clock::now();
    while (!run.window->shouldClose()) {
        run.window->pollEvents();
        if (run.window->minimised()) {
            run.window->waitEvents();
            continue;
        }
        const double seconds = millisecondsSince(last) / 1000.0;
        last = Clock::now();
        frameTimes.add(seconds * 1000.0);
        if (framesDone > 0) lastFrameMs = seconds * 1000.0;

        GLFWwindow* w = run.window->handle();
        if (keys.pressed(w, GLFW_KEY_F1)) showPanel = !showPanel;
        if (!d.window->ui().wantsKeyboard()) {
            if (keys.pressed(w, GLFW_KEY_N)) session.jumpToNearestView();
            if (keys.pressed(w, GLFW_KEY_R)) session.reset();
            if (keys.pressed(w, GLFW_KEY_K)) session.addKeyframe();
            if (keys.pressed(w, GLFW_KEY_ESCAPE)) break;
        }
        session.update(readInput(w, d.window->ui(), look), seconds);

        shell::WindowFrames& wf = *d.window;
        // Dynamic resolution, decided before the frame begins: a new internal size
        // re-creates the render targets, which frames in flight may still read, so they
        // finish first (rare: the scale moves in steps, and settles).
        {
            const VkExtent2D window = d.window->extent();
            const ibr::Camera full = session.camera(int(window.width), int(window.height));
            if (resolution.beginFrame(full, lastFrameMs)) {
                TESSERA_CHECK(wf.waitAll());
                logInfo("dynamic resolution: {}", resolution.describe(int(window.width), int(window.height)));
            }
        }
        TESSERA_TRY(shell::WindowFrame frame, wf.begin());
        if (frame.image) {
            const VkExtent2D extent = frame.extent;
            const ui::RenderSize render = resolution.renderSize(int(extent.width), int(extent.height));
            const VkExtent2D renderExtent{uint32_t(render.width), uint32_t(render.height)};
            const ibr::Camera camera = session.camera(int(renderExtent.width), int(renderExtent.height));
            const double hostStart = threadCpuMs();
            d.renderer->prefetch(camera);
            TESSERA_CHECK(d.renderer->recordFrame(frame.cmd, camera, session.panel().settings));

            const auto uiStart = Clock::now();
            wf.ui().beginFrame();
            if (showPanel) {
                ui::PanelInput input;
                input.frameTimes = &frameTimes;
                input.stats = d.renderer->lastStats();
                input.views = &d.renderer->views();
                input.failedViews = d.renderer->failedViews();
                input.gpuBudgetBytes = o.gpuBudgetMb << 20;
                input.uiCpuMs = uiMs;
                input.hostCpuMs = hostMs;
                input.dynamicResolution = resolution.enabled();
                input.resolutionScale = resolution.scale();
                input.refining = resolution.refining();
                input.targetFps = o.shared.targetFps;
                input.renderWidth = int(renderExtent.width);
                input.renderHeight = int(renderExtent.height);
                session.describe(input);
                session.apply(ui::drawDebugPanel(input, session.panel()));
            }
            wf.recordPresent(frame, d.renderer->outputImage(), renderExtent);
            uiMs = millisecondsSince(uiStart);
            const bool lastFrame = screenshot && framesDone + 1 >= o.screenshotFrames;
            if (lastFrame) TESSERA_CHECK(wf.recordScreenshot(frame));
            TESSERA_CHECK(wf.submit(frame));
            hostMs = threadCpuMs() - hostStart;  // shown with the next frame
            ++framesDone;
            if (lastFrame) {
                TESSERA_CHECK(wf.waitAll());
                TESSERA_TRY(auto pixels, wf.screenshotPixels());
                TESSERA_CHECK(shell::writePng(o.screenshot, static_cast<int>(extent.width),
                                       static_cast<int>(extent.height), pixels));
                logInfo("screenshot: {} ({}x{}, {} frames)", o.screenshot, extent.width, extent.height, framesDone);
                break;
            }
        } else {
            TESSERA_CHECK(wf.submit(frame));
        }
        TESSERA_CHECK(wf.recreateIfNeeded(frame));
    }
    TESSERA_CHECK(d.window->waitAll());
    return {};
}

}  // namespace

Status runWindowed(const ViewerOptions& o, const RendererFactory& factory) {
    std::pair<int, int> size{1280, 720};
    if (!o.size.empty()) {
        TESSERA_TRY(size, shell::parseSize(o.size));
    }
    TESSERA_TRY(shell::WindowedGpu run,
                shell::WindowedGpu::open("tessera-view " + o.package, size, o.shared.gpuContextOptions()));
    vk::Device& device = *run.device;

    Status status;
    {
        DeviceObjects d;
        TESSERA_TRY(d.renderer, factory(device, o.package, rendererOptions(o)));
        reportLayerCount(o, *d.renderer);
        TESSERA_TRY(d.window, shell::WindowFrames::create(run));
        status = loop(o, run, d);
        (void)device.waitIdle();
        d.window.reset();
    }
    // The swapchain went through the deletion queue: empty it before the surface goes.
    TESSERA_CHECK(device.waitIdle());
    run.device.reset();
    shell::reportValidation(run.instance);
    return status;
}

}  // namespace tessera::app
