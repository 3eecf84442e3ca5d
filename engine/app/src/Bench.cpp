#include "Bench.h"

#include <chrono>
#include <optional>

#include "SceneCameras.h"
#include "tessera/core/Log.h"
#include "tessera/vulkan/FrameRing.h"

namespace tessera::app {
namespace {

struct ModeTimes {
    double wallMs = 0;  // per frame, submission to completion, frames in flight overlapping
    renderer::FrameStats sum;
    int frames = 0;
};

void accumulate(renderer::FrameStats& sum, const renderer::FrameStats& s) {
    sum.gpuPlanarMs += s.gpuPlanarMs;
    sum.gpuWarpMs += s.gpuWarpMs;
    sum.gpuBlendMs += s.gpuBlendMs;
    sum.gpuHoleFillMs += s.gpuHoleFillMs;
    sum.gpuTotalMs += s.gpuTotalMs;
    sum.cpuSelectMs += s.cpuSelectMs;
    sum.cpuWarpSolveMs += s.cpuWarpSolveMs;
    sum.cpuRecordMs += s.cpuRecordMs;
}

}  // namespace

Status runBench(const ViewerOptions& o, const RendererFactory& factory) {
    std::pair<int, int> size{1280, 720};
    if (!o.size.empty()) {
        TESSERA_TRY(size, parseSize(o.size));
    }
    GpuContextOptions gpu;
    gpu.deviceIndex = o.device;
    gpu.validation = o.validation;
    TESSERA_TRY(vk::Instance instance, createInstance(gpu));
    TESSERA_TRY(auto device, createDevice(instance, gpu, VK_NULL_HANDLE));
    renderer::RendererOptions rendererOptions;
    rendererOptions.gpuBudgetBytes = o.gpuBudgetMb << 20;
    TESSERA_TRY(auto renderer, factory(*device, o.package, rendererOptions));
    auto path = builtinPath(*renderer, "default");
    if (!path) return path.error().withContext(o.package);
    TESSERA_TRY(vk::FrameRing ring, vk::FrameRing::create(*device));
    std::optional<vk::FrameRing> frames(std::move(ring));  // destroyed before the device

    const int count = o.benchFrames;
    std::vector<ibr::Camera> cameras;
    for (int i = 0; i < count; ++i)
        cameras.push_back(path->cameraAt(path->startTime() + path->duration() * i / std::max(1, count - 1),
                                         size.first, size.second));
    // Every view the path needs is resident before timing starts.
    for (const ibr::Camera& camera : cameras) TESSERA_CHECK(renderer->waitForViews(camera));

    logInfo("{}: {} frames per mode at {}x{} on {}", o.package, count, size.first, size.second, device->info().name);
    logInfo("{:<10} {:>8} {:>9} {:>8} {:>8} {:>8} {:>8} {:>8} {:>9} {:>8}", "mode", "FPS", "frame ms", "planar",
            "warp", "blend", "holes", "GPU all", "solve CPU", "rec CPU");
    for (renderer::RenderMode mode : renderer::kAllModes) {
        renderer::RenderSettings settings;
        settings.mode = mode;
        ModeTimes t;
        // One warm-up frame per mode (pipelines, caches), then the timed ones.
        for (int pass = 0; pass < 2; ++pass) {
            const auto start = std::chrono::steady_clock::now();
            const int n = pass == 0 ? 1 : count;
            for (int i = 0; i < n; ++i) {
                TESSERA_TRY(vk::Frame frame, frames->begin());
                if (pass == 1 && i >= 2) accumulate(t.sum, renderer->lastStats());  // read one ring turn late
                TESSERA_CHECK(renderer->recordFrame(frame.cmd, cameras[static_cast<size_t>(i)], settings));
                TESSERA_CHECK(frames->submit());
            }
            TESSERA_CHECK(frames->waitAll());
            if (pass == 1) {
                t.frames = std::max(1, n - 2);
                t.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / n;
            }
        }
        const double k = 1.0 / t.frames;
        logInfo("{:<10} {:>8.1f} {:>9.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>9.2f} {:>8.2f}",
                renderer::modeName(mode), 1000.0 / t.wallMs, t.wallMs, t.sum.gpuPlanarMs * k, t.sum.gpuWarpMs * k,
                t.sum.gpuBlendMs * k, t.sum.gpuHoleFillMs * k, t.sum.gpuTotalMs * k, t.sum.cpuWarpSolveMs * k,
                t.sum.cpuRecordMs * k);
    }
    TESSERA_CHECK(device->waitIdle());
    frames.reset();
    renderer.reset();
    device.reset();
    reportValidation(instance);
    return {};
}

}  // namespace tessera::app
