#include "Bench.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>

#include "SceneCameras.h"
#include "ViewerGpu.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/core/ThreadClock.h"
#include "tessera/eval/BenchResults.h"
#include "tessera/eval/Plot.h"
#include "tessera/shell/ImageOutput.h"
#include "tessera/shell/SizeOption.h"
#include "tessera/ui/DynamicResolution.h"
#include "tessera/vulkan/FrameRing.h"

namespace tessera::app {
namespace {

// The renderer reads a frame's GPU timestamps when its ring slot comes round again, so the
// GPU times in lastStats() after recording frame k are those of frame k - framesInFlight;
// the CPU times are frame k's own.
void addCpuTimes(eval::PassSamples& p, const renderer::FrameStats& s) {
    p.cpuSolve.push_back(s.cpuWarpSolveMs);
    p.cpuRecord.push_back(s.cpuRecordMs);
}

void addGpuTimes(eval::PassSamples& p, const renderer::FrameStats& s) {
    p.layers.push_back(s.gpuLayersMs);
    p.warpSolve.push_back(s.gpuWarpSolveMs);
    p.blend.push_back(s.gpuBlendMs);
    p.holes.push_back(s.gpuHoleFillMs);
    p.gpuTotal.push_back(s.gpuTotalMs);
    if (s.fragmentsCounted && s.fragmentPixels > 0 && s.fragmentLayers > 0) {
        uint64_t planar = 0, warp = 0;
        for (size_t i = 0; i < s.planarFragments.size(); ++i) {
            planar += s.planarFragments[i];
            warp += s.warpFragments[i];
        }
        const double perLayer = double(s.fragmentPixels) * s.fragmentLayers;
        p.planarFragments.push_back(double(planar) / perLayer);
        p.warpFragments.push_back(double(warp) / perLayer);
        p.blendFragments.push_back(double(s.blendFragments) / double(s.fragmentPixels));
    }
}

Status writeBenchPlot(const std::string& path, const eval::BenchResults& r) {
    eval::BoxPlot plot;
    plot.title =
        fmt::format("frame time per mode, {}x{}, {} frames each", r.width, r.height, r.frames);
    plot.yLabel = "frame ms";
    for (size_t m = 0; m < r.modes.size(); ++m)
        plot.groups.push_back({r.modes[m], eval::paletteColour(m), r.frameMs[m]});
    const eval::Image image = eval::renderBoxPlot(plot);
    return shell::writePng(path, image.width, image.height, image.pixels);
}

}  // namespace

std::string benchPlotPath(const ViewerOptions& o) {
    if (!o.plot.empty()) return o.plot;
    if (o.json.empty()) return {};
    return std::filesystem::path(o.json).replace_extension(".png").string();
}

// The windowed viewer's dynamic resolution, driven headless along the same walk: the
// selective mode, the camera always moving, each frame at the scale the controller asks;
// what scale it settles at and what frame rate it then holds. (The window adds presenting
// and the UI; this is the renderer's share.)
Status benchDynamicResolution(const ViewerOptions& o, renderer::Renderer& renderer, vk::FrameRing& frames,
                              const ibr::CameraPath& path, std::pair<int, int> size) {
    ui::DynamicResolutionOptions options;
    options.targetMs = 1000.0 / o.shared.targetFps;
    ui::DynamicResolution resolution(options);
    const int count = std::max(o.benchFrames, 4 * options.settleFrames * 7);
    std::vector<double> ms, scales;
    Progress progress("bench: dynamic resolution", uint64_t(count), "frames");
    for (int i = 0; i < count; ++i) {
        const int w = ui::DynamicResolution::scaled(size.first, resolution.scale());
        const int h = ui::DynamicResolution::scaled(size.second, resolution.scale());
        const ibr::Camera camera =
            path.cameraAt(path.startTime() + path.duration() * i / std::max(1, count - 1), w, h);
        renderer::RenderSettings settings = o.renderSettings();
                const auto start = std::chrono::steady_clock::now();
        TESSERA_TRY(vk::Frame frame, frames.begin());
        TESSERA_CHECK(renderer.recordFrame(frame.cmd, camera, settings));
        TESSERA_CHECK(frames.submit());
        TESSERA_CHECK(frames.waitAll());
        const double frameMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        ms.push_back(frameMs);
        scales.push_back(resolution.scale());
        resolution.update(frameMs, true);
        progress.advance();
    }
    progress.finish();
    // The second half: after the controller has settled.
    std::vector<double> tail(ms.begin() + std::ptrdiff_t(ms.size() / 2), ms.end());
    std::sort(tail.begin(), tail.end());
    const double median = tail[tail.size() / 2];
    const double lo = *std::min_element(scales.begin() + std::ptrdiff_t(scales.size() / 2), scales.end());
    const double hi = *std::max_element(scales.begin() + std::ptrdiff_t(scales.size() / 2), scales.end());
    int changes = 0;
    for (size_t i = scales.size() / 2 + 1; i < scales.size(); ++i) changes += scales[i] != scales[i - 1];
    logInfo("dynamic resolution (selective, target {:g} fps, {} frames): settled at {:.0f}% ({}x{} of {}x{}){}, "
            "median frame {:.1f} ms = {:.1f} fps over the second half ({} scale changes there)",
            o.shared.targetFps, count, 100 * scales.back(), ui::DynamicResolution::scaled(size.first, scales.back()),
            ui::DynamicResolution::scaled(size.second, scales.back()), size.first, size.second,
            lo != hi ? fmt::format(" (between {:.0f}% and {:.0f}%)", 100 * lo, 100 * hi) : std::string(), median,
            1000.0 / median, changes);
    return {};
}

Status runBench(const ViewerOptions& o, const RendererFactory& factory) {
    std::pair<int, int> size{1280, 720};
    if (!o.size.empty()) {
        TESSERA_TRY(size, shell::parseSize(o.size));
    }
    TESSERA_TRY(HeadlessGpu gpu, HeadlessGpu::open(o, factory));
    const std::unique_ptr<vk::Device>& device = gpu.device;
    const std::unique_ptr<renderer::Renderer>& renderer = gpu.renderer;
    auto path = builtinPath(*renderer, "default");
    if (!path) return path.error().withContext(o.package);
    TESSERA_TRY(vk::FrameRing ring, vk::FrameRing::create(*device));
    std::optional<vk::FrameRing> frames(std::move(ring));  // destroyed before the device
    const size_t inFlight = frames->framesInFlight();

    const int count = o.benchFrames;
    std::vector<ibr::Camera> cameras;
    for (int i = 0; i < count; ++i)
        cameras.push_back(
            path->cameraAt(path->startTime() + path->duration() * i / std::max(1, count - 1),
                           size.first, size.second));
    // Every view the path needs is resident before timing starts.
    for (const ibr::Camera& camera : cameras) TESSERA_CHECK(renderer->waitForViews(camera));

    eval::BenchResults results;
    for (renderer::RenderMode mode : renderer::kAllModes)
        results.modes.push_back(renderer::modeName(mode));
    results.frameMs.resize(results.modes.size());
    results.hostMs.resize(results.modes.size());
    results.passes.resize(results.modes.size());
    results.device = device->info().name;
    results.width = size.first;
    results.height = size.second;
    results.frames = count;
    results.layers = renderer->viewsPerFrame();
    logInfo("{}: {} frames per mode at {}x{} on {}, modes interleaved", o.package, count,
            size.first, size.second, results.device);

    // Which mode each frame begun so far rendered (-1: warm-up or flush, not counted).
    std::vector<int> frameMode;
    auto renderOne = [&](const ibr::Camera& camera, size_t mode, bool timed) -> Status {
        renderer::RenderSettings settings = o.renderSettings();
        settings.mode = renderer::kAllModes[mode];
        const auto start = std::chrono::steady_clock::now();
        const double hostStart = threadCpuMs();
        TESSERA_TRY(vk::Frame frame, frames->begin());
        TESSERA_CHECK(renderer->recordFrame(frame.cmd, camera, settings));
        TESSERA_CHECK(frames->submit());
        const double hostMs = threadCpuMs() - hostStart;  // selection, solve, recording, submission
        TESSERA_CHECK(frames->waitAll());
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        const renderer::FrameStats stats = renderer->lastStats();
        frameMode.push_back(timed ? static_cast<int>(mode) : -1);
        if (timed) {
            results.frameMs[mode].push_back(ms);
            results.hostMs[mode].push_back(hostMs);
            addCpuTimes(results.passes[mode], stats);
        }
        if (frameMode.size() > inFlight) {
            const int earlier = frameMode[frameMode.size() - 1 - inFlight];
            if (earlier >= 0) addGpuTimes(results.passes[static_cast<size_t>(earlier)], stats);
        }
        return {};
    };

    const size_t modes = results.modes.size();
    // Warm-up: pipelines, caches and clocks settle; a few frames of every mode.
    const int warmUp = std::min(count, std::max(3, static_cast<int>(inFlight) * 2));
    for (int i = 0; i < warmUp; ++i)
        for (size_t m = 0; m < modes; ++m)
            TESSERA_CHECK(renderOne(cameras[static_cast<size_t>(i)], m, false));
    Progress progress("bench", static_cast<uint64_t>(count) * modes, "frames");
    for (int i = 0; i < count; ++i)
        for (size_t m = 0; m < modes; ++m) {
            TESSERA_CHECK(renderOne(cameras[static_cast<size_t>(i)], m, true));
            progress.advance();
        }
    // A ring turn more, so that the last timed frames' GPU times come back too.
    for (size_t f = 0; f < inFlight; ++f)
        TESSERA_CHECK(renderOne(cameras.back(), f % modes, false));
    progress.finish();
    if (o.shared.dynamicResolution) TESSERA_CHECK(benchDynamicResolution(o, *renderer, *frames, *path, size));

    std::string table = eval::benchTable(results);
    table.pop_back();  // logInfo ends the line
    logInfo("{}", table);
    if (!o.json.empty()) {
        TESSERA_CHECK(writeTextFileAtomic(o.json, eval::benchJson(results).dump(2) + "\n"));
        logInfo("wrote {}", o.json);
    }
    if (const std::string plot = benchPlotPath(o); !plot.empty()) {
        TESSERA_CHECK(writeBenchPlot(plot, results));
        logInfo("wrote {}", plot);
    }
    TESSERA_CHECK(device->waitIdle());
    frames.reset();
    return gpu.close();
}

}  // namespace tessera::app
