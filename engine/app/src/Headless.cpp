#include "Headless.h"

#include <chrono>
#include <filesystem>

#include "HeadlessPanel.h"
#include "SceneCameras.h"
#include "ViewerGpu.h"
#include "tessera/app/StreamingStats.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/shell/ImageOutput.h"
#include "tessera/shell/SizeOption.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

struct FramePlan {
    std::vector<ibr::Camera> cameras;
    int width = 0, height = 0;
};

Result<FramePlan> planFrames(const ViewerOptions& o, const renderer::Renderer& renderer,
                             const std::optional<ibr::CameraPath>& loaded) {
    std::optional<std::pair<int, int>> size;
    if (!o.size.empty()) {
        TESSERA_TRY(size, shell::parseSize(o.size));
    }
    FramePlan plan;
    if (!o.cameraOf.empty()) {
        TESSERA_TRY(ibr::Camera camera, cameraOf(renderer, o.cameraOf, size));
        plan.width = camera.width();
        plan.height = camera.height();
        plan.cameras.push_back(camera);
        return plan;
    }
    ibr::CameraPath path;
    if (loaded) {
        path = *loaded;
    } else {
        TESSERA_TRY(path, builtinPath(renderer, o.path));
    }
    if (size) {
        plan.width = size->first;
        plan.height = size->second;
    } else if (!renderer.views().empty()) {
        plan.width = renderer.views().front().camera.width();
        plan.height = renderer.views().front().camera.height();
    } else {
        plan.width = 1280;
        plan.height = 720;
    }
    const int64_t frames = path.frameCount(o.fps);
    if (frames > o.maxFrames)
        return makeError("the camera path{} lasts {:g} s: {} frames at {:g} fps, more than "
                         "--max-frames {} (raise it to render them all)",
                         o.path.empty() ? std::string() : " " + o.path, path.duration(), frames,
                         o.fps, o.maxFrames);
    for (int64_t i = 0; i < frames; ++i)
        plan.cameras.push_back(path.cameraAt(path.startTime() + i / o.fps, plan.width, plan.height));
    return plan;
}

}  // namespace

Status runHeadless(const ViewerOptions& o, const RendererFactory& factory,
                   const std::optional<ibr::CameraPath>& path) {
    TESSERA_TRY(HeadlessGpu gpu, HeadlessGpu::open(o, factory));
    const std::unique_ptr<vk::Device>& device = gpu.device;
    const std::unique_ptr<renderer::Renderer>& renderer = gpu.renderer;

    auto planned = planFrames(o, *renderer, path);
    if (!planned) return planned.error().withContext(o.package);
    const FramePlan& plan = *planned;

    const fs::path out(o.out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) return makeError("{}: cannot create the output folder: {}", o.out, ec.message());
    std::optional<shell::VideoEncoder> video;
    if (!o.video.empty()) {
        TESSERA_TRY(auto encoder, shell::VideoEncoder::start(o.video, plan.width, plan.height, o.fps));
        video.emplace(std::move(encoder));
    }

    renderer::RenderSettings settings = o.renderSettings();
    TESSERA_TRY(settings.mode, renderer::modeFromName(o.mode));
    settings.labelTint = o.labelTint;
    settings.fillHoles = !o.noFill;
    logInfo("{}: rendering {} frame(s) of {}x{} ({} mode) into {}", o.package, plan.cameras.size(),
            plan.width, plan.height, o.mode, o.out);
    std::unique_ptr<HeadlessPanel> panel;
    ui::FrameTimeGraph frameTimes;
    ui::PanelState panelState;
    panelState.settings = settings;
    if (o.panel) {
        TESSERA_TRY(panel, HeadlessPanel::create(*device, uint32_t(plan.width), uint32_t(plan.height),
                                                 1.0 / o.fps));
    }
    Progress progress("frames", plan.cameras.size(), "frames");
    StreamingStats streaming;
    for (size_t i = 0; i < plan.cameras.size(); ++i) {
        const auto frameStart = std::chrono::steady_clock::now();
        TESSERA_TRY(std::vector<uint8_t> pixels, renderer->renderToPixels(plan.cameras[i], settings));
        streaming.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart)
                          .count(),
                      renderer->lastStats());
        if (panel) {
            frameTimes.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                                     frameStart)
                               .count());
            ui::PanelInput input;
            input.frameTimes = &frameTimes;
            input.stats = renderer->lastStats();
            input.views = &renderer->views();
            input.failedViews = renderer->failedViews();
            input.gpuBudgetBytes = o.gpuBudgetMb << 20;
            input.cameraPosition = plan.cameras[i].centre();
            TESSERA_CHECK(panel->drawOver(pixels, input, panelState));
        }
        TESSERA_CHECK(shell::writePng(out / shell::frameFileName(static_cast<int>(i)), plan.width, plan.height,
                                      pixels));
        if (video) TESSERA_CHECK(video->addFrame(pixels));
        progress.advance();
    }
    const double seconds = progress.finish();
    if (video) TESSERA_CHECK(video->finish());
    logInfo("wrote {} frame(s) to {} in {:.2f} s ({:.1f} ms per frame){}", plan.cameras.size(), o.out,
            seconds, 1000.0 * seconds / static_cast<double>(plan.cameras.size()),
            video ? fmt::format(", video {}", o.video) : std::string());
    logInfo("{}", streaming.summary(o.fps));
    TESSERA_CHECK(device->waitIdle());
    panel.reset();
    return gpu.close();
}

}  // namespace tessera::app
