#pragma once
// The Renderer implementation: streaming state (SelectiveRenderer.cpp) and frame recording
// (FrameRecorder.cpp).

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "FrameCore.h"
#include "FrameTargets.h"
#include "GpuView.h"
#include "RendererPipelines.h"
#include "ViewLoader.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/vulkan/FragmentCounter.h"
#include "tessera/vulkan/GpuTimer.h"
#include "tessera/vulkan/StagingRing.h"

namespace tessera::renderer {

// GPU timer passes.
enum TimerPass : uint32_t { kTimerLayers, kTimerBlend, kTimerFill, kTimerTotal, kTimerWarpSolve,
                            kTimerPasses };

// Fragment counters: each layer's planar and warp batches, and the blend (one fragment per
// output pixel: the counts' yardstick).
constexpr uint32_t fragmentsPlanar(size_t layer) { return uint32_t(layer); }
constexpr uint32_t fragmentsWarp(size_t layer) { return uint32_t(kMaxViewsPerFrame + layer); }
constexpr uint32_t kFragmentsBlend = 2 * kMaxViewsPerFrame;
constexpr uint32_t kFragmentCounters = kFragmentsBlend + 1;

class SelectiveRenderer final : public Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(vk::Device& device,
                                                    const std::filesystem::path& package,
                                                    const RendererOptions& options);
    ~SelectiveRenderer() override;

    const std::vector<ViewInfo>& views() const override { return m_views; }
    const std::vector<TestCamera>& testCameras() const override { return m_testCameras; }
    int viewsPerFrame() const override { return m_options.viewsPerFrame; }
    std::vector<std::string> failedViews() const override { return m_loader->failures(); }
    void prefetch(const ibr::Camera& camera) override;
    Status waitForViews(const ibr::Camera& camera) override;
    Status recordFrame(VkCommandBuffer cmd, const ibr::Camera& camera,
                       const RenderSettings& settings) override;
    VkImage outputImage() const override { return m_targets ? m_targets->output.get() : nullptr; }
    VkImageView outputView() const override {
        return m_targets ? m_targets->output.view.get() : nullptr;
    }
    FrameStats lastStats() const override { return m_stats; }
    Result<std::vector<uint8_t>> renderToPixels(const ibr::Camera& camera,
                                                const RenderSettings& settings) override;
    Status setViewLabels(uint32_t view, std::span<const uint8_t> labels) override;
    Result<std::vector<std::array<float, 2>>> lastWarpVertices(int layer) override;

private:
    explicit SelectiveRenderer(vk::Device& device) : m_device(device) {}
    // Evicts least recently used views (not in `keep`) until `bytes` more fit the budget.
    bool makeRoom(uint64_t bytes, const std::vector<int>& keep);
    // The first view that failed to decode, as an error naming the package and the view.
    Status checkNoFailedView() const;
    Status upload(VkCommandBuffer cmd, vk::StagingRing& staging, int view);
    // Resident views whose labels changed get their new quad records (into `cmd`).
    Status refreshRelabelled(VkCommandBuffer cmd);
    Status ensureTargets(VkExtent2D extent);
    void readTimer(uint32_t slot);
    Status record(VkCommandBuffer cmd, uint32_t slot, const ibr::Camera& camera,
                  const RenderSettings& settings, const std::vector<int>& chosen);
    // The steps of record(), in its order (FrameRecorder.cpp).
    // The frame's layers: the views drawn, one per layer, and where their warp vertices are.
    struct FrameLayers {
        std::vector<std::shared_ptr<const ViewData>> data;
        bool warpOnDevice = false;
        std::array<uint32_t, gpu::kMaxLayers> first{}, count{};  // per layer: its warp vertex range
    };
    // This slot's uniforms and blend depth images; the chosen views' data.
    Result<std::vector<std::shared_ptr<const ViewData>>> writeUniforms(uint32_t slot, const ibr::Camera& camera,
                                                                       const RenderSettings& settings,
                                                                       const std::vector<int>& chosen);
    // Where SWARP is solved; on the CPU, the solve and its vertices uploaded.
    Status prepareWarps(uint32_t slot, const ibr::Camera& camera, const RenderSettings& settings,
                        const std::vector<int>& chosen, FrameLayers& layers);
    void recordFrameStart(VkCommandBuffer cmd, uint32_t slot);
    void recordLayers(VkCommandBuffer cmd, uint32_t slot, size_t mode, const std::vector<int>& chosen,
                      const FrameLayers& layers);
    void recordHoleTilesReset(VkCommandBuffer cmd);
    void recordBlend(VkCommandBuffer cmd, uint32_t slot, size_t layerCount);
    // Pull-push hole filling, the hole count for the host, the output left for sampling.
    void recordFill(VkCommandBuffer cmd, uint32_t slot, const RenderSettings& settings);

    vk::Device& m_device;
    // The Vulkan device is the CPU (lavapipe): WarpSolve::Auto solves on worker threads.
    bool m_cpuDevice = false;
    bool m_deviceWarp = false;  // views carry the device solve's data (RendererOptions::warpSolve)
    RendererOptions m_options;
    std::shared_ptr<const format::PackageReader> m_reader;
    std::unique_ptr<ViewLoader> m_loader;
    std::vector<ViewInfo> m_views;
    // Which views a frame draws (after m_reader, which it reads footprints from).
    ViewChooser m_chooser;
    std::vector<TestCamera> m_testCameras;
    std::vector<std::optional<GpuView>> m_gpuViews;
    uint64_t m_residentBytes = 0;
    std::vector<bool> m_relabelled;  // per view: resident quads are older than its labels

    std::optional<RendererPipelines> m_pipelines;
    std::optional<vk::StagingRing> m_staging;
    std::optional<vk::GpuTimer> m_timer;
    std::optional<vk::FragmentCounter> m_fragments;
    std::vector<vk::Buffer> m_uniforms;      // per slot
    std::vector<vk::Buffer> m_holeCounters;  // per slot: pixels the blend left empty
    std::vector<uint64_t> m_slotPixels;      // per slot: output pixels of its last frame
    std::vector<vk::Buffer> m_warpVertices;  // per slot, grown on demand
    // The last frame's warp batch per layer (lastWarpVertices): device or host, its range.
    struct WarpBatch {
        bool onDevice = false;
        int view = -1;
        uint32_t slot = 0, first = 0, count = 0;
    };
    std::array<WarpBatch, gpu::kMaxLayers> m_lastWarp{};
    vk::Owned<VkDescriptorPool> m_framePool;
    std::vector<VkDescriptorSet> m_frameSets;  // per slot
    std::optional<FrameTargets> m_targets;
    uint64_t m_frame = 0;
    FrameStats m_stats;
};

}  // namespace tessera::renderer
