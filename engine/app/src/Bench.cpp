#include "Bench.h"

#include <chrono>
#include <filesystem>
#include <optional>

#include "ImageOutput.h"
#include "SceneCameras.h"
#include "tessera/core/FileIO.h"
#include "tessera/core/Log.h"
#include "tessera/core/Progress.h"
#include "tessera/core/ThreadClock.h"
#include "tessera/eval/BenchResults.h"
#include "tessera/eval/Plot.h"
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
    p.planar.push_back(s.gpuPlanarMs);
    p.warp.push_back(s.gpuWarpMs);
    p.blend.push_back(s.gpuBlendMs);
    p.holes.push_back(s.gpuHoleFillMs);
    p.gpuTotal.push_back(s.gpuTotalMs);
}

Status writeBenchPlot(const std::string& path, const eval::BenchResults& r) {
    eval::BoxPlot plot;
    plot.title =
        fmt::format("frame time per mode, {}x{}, {} frames each", r.width, r.height, r.frames);
    plot.yLabel = "frame ms";
    for (size_t m = 0; m < r.modes.size(); ++m)
        plot.groups.push_back({r.modes[m], eval::paletteColour(m), r.frameMs[m]});
    const eval::Image image = eval::renderBoxPlot(plot);
    return writePng(path, image.width, image.height, image.pixels);
}

}  // namespace

std::string benchPlotPath(const ViewerOptions& o) {
    if (!o.plot.empty()) return o.plot;
    if (o.json.empty()) return {};
    return std::filesystem::path(o.json).replace_extension(".png").string();
}

Status runBench(const ViewerOptions& o, const RendererFactory& factory) {
    std::pair<int, int> size{1280, 720};
    if (!o.size.empty()) {
        TESSERA_TRY(size, parseSize(o.size));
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
    logInfo("{}: {} frames per mode at {}x{} on {}, modes interleaved", o.package, count,
            size.first, size.second, results.device);

    // Which mode each frame begun so far rendered (-1: warm-up or flush, not counted).
    std::vector<int> frameMode;
    auto renderOne = [&](const ibr::Camera& camera, size_t mode, bool timed) -> Status {
        renderer::RenderSettings settings;
        settings.mode = renderer::kAllModes[mode];
        settings.blendViews = o.blendViews;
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
