#include "SelectiveRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>

#include "tessera/format/ViewExposure.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Pipelines.h"
#include "tessera/vulkan/Transfer.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::renderer {
namespace {

constexpr VkDeviceSize kStagingBytesPerFrame = 8ull << 20;
constexpr int kUploadsPerFrame = 2;  // a frame never stalls on more than this much copying

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::open(vk::Device& device,
                                                 const std::filesystem::path& package,
                                                 const RendererOptions& options) {
    return SelectiveRenderer::create(device, package, options);
}

static_assert(kMaxViewsPerFrame == gpu::kMaxLayers, "one layer per view drawn");

Result<std::unique_ptr<Renderer>> SelectiveRenderer::create(vk::Device& device,
                                                            const std::filesystem::path& package,
                                                            const RendererOptions& options) {
    std::unique_ptr<SelectiveRenderer> r(new SelectiveRenderer(device));
    r->m_options = options;
    r->m_cpuDevice = device.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    TESSERA_TRY(auto reader, format::PackageReader::open(package));
    r->m_reader = std::make_shared<const format::PackageReader>(std::move(reader));
    std::vector<ibr::Camera> cameras;
    for (uint32_t v = 0; v < r->m_reader->viewCount(); ++v) {
        TESSERA_TRY(auto cam, r->m_reader->camera(v));
        if (Status usable = ibr::checkCameraRecord(cam); !usable)
            return usable.error().withContext(
                fmt::format("{}: view {} ({})", r->m_reader->name(), v, cam.name));
        r->m_views.push_back({cam.name, ibr::cameraFromRecord(cam)});
        cameras.push_back(r->m_views.back().camera);
    }
    {
        TESSERA_TRY(auto meta, r->m_reader->metadata());
        TESSERA_TRY(auto exposures, format::viewExposures(meta, r->m_views.size(), r->m_reader->name()));
        for (size_t v = 0; v < exposures.size(); ++v) r->m_views[v].exposure = exposures[v];
    }
    r->m_chooser = ViewChooser(*r->m_reader, std::move(cameras), options.coverageWeight);
    r->m_options.viewsPerFrame = options.viewsPerFrame > 0 ? std::min(options.viewsPerFrame, gpu::kMaxLayers)
                                                           : r->m_chooser.defaultLayerCount();
    TESSERA_TRY(r->m_testCameras, frame::testCamerasOf(*r->m_reader));
    r->m_gpuViews.resize(r->m_views.size());
    r->m_relabelled.resize(r->m_views.size(), false);
    int threads = options.loaderThreads;
    if (threads <= 0) threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
    r->m_deviceWarp = options.warpSolve == WarpSolve::Device ||
                      (options.warpSolve == WarpSolve::Auto && !r->m_cpuDevice);
    r->m_loader = std::make_unique<ViewLoader>(r->m_reader, threads, options.hostBudgetBytes,
                                               r->m_deviceWarp);

    TESSERA_TRY(r->m_pipelines, RendererPipelines::create(device));
    TESSERA_TRY(r->m_staging, vk::StagingRing::create(device, kStagingBytesPerFrame));
    TESSERA_TRY(r->m_timer, vk::GpuTimer::create(device, kTimerPasses));
    TESSERA_TRY(r->m_fragments, vk::FragmentCounter::create(device, kFragmentCounters));
    const uint32_t slots = device.framesInFlight();
    const std::array sizes{VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots}};
    TESSERA_TRY(r->m_framePool, vk::createDescriptorPool(device, slots, sizes, "frame sets"));
    for (uint32_t s = 0; s < slots; ++s) {
        TESSERA_TRY(auto ubo, vk::createBuffer(device, sizeof(gpu::FrameUniforms),
                                               VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                               vk::MemoryUsage::Upload, "frame uniforms"));
        TESSERA_TRY(auto set, vk::allocateDescriptorSet(device, r->m_framePool.get(),
                                                        r->m_pipelines->frameSet.get()));
        const VkDescriptorBufferInfo info{ubo.get(), 0, sizeof(gpu::FrameUniforms)};
        const VkWriteDescriptorSet w = vk::bufferWrite(set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &info);
        vkUpdateDescriptorSets(device.handle(), 1, &w, 0, nullptr);
        r->m_uniforms.push_back(std::move(ubo));
        TESSERA_TRY(auto holes, vk::createBuffer(device, sizeof(uint32_t),
                                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                 vk::MemoryUsage::Readback, "hole counter"));
        r->m_holeCounters.push_back(std::move(holes));
        r->m_slotPixels.push_back(0);
        r->m_frameSets.push_back(set);
        r->m_warpVertices.emplace_back();
    }
    return std::unique_ptr<Renderer>(std::move(r));
}

SelectiveRenderer::~SelectiveRenderer() {
    m_loader.reset();  // joins the workers before the reader goes
}

void SelectiveRenderer::prefetch(const ibr::Camera& camera) {
    // A few beyond the frame's own views, so that moving on finds them decoded.
    m_loader->request(m_chooser.rankAll(camera, m_options.viewsPerFrame + 2,
                              [&](int v) { return !m_loader->failed(v); }));
}

bool SelectiveRenderer::makeRoom(uint64_t bytes, const std::vector<int>& keep) {
    while (m_residentBytes + bytes > m_options.gpuBudgetBytes) {
        int victim = -1;
        for (size_t v = 0; v < m_gpuViews.size(); ++v) {
            if (!m_gpuViews[v] || std::count(keep.begin(), keep.end(), int(v))) continue;
            if (victim < 0 || m_gpuViews[v]->lastUsed < m_gpuViews[size_t(victim)]->lastUsed)
                victim = int(v);
        }
        if (victim < 0) return false;
        m_residentBytes -= m_gpuViews[size_t(victim)]->bytes;
        m_gpuViews[size_t(victim)].reset();  // retired: in-flight frames keep it alive
    }
    return true;
}

Status SelectiveRenderer::upload(VkCommandBuffer cmd, vk::StagingRing& staging, int view) {
    auto data = m_loader->get(view);
    if (!data || m_gpuViews[size_t(view)]) return {};
    TESSERA_TRY(auto gpuView, uploadView(m_device, staging, cmd, *data, *m_pipelines));
    gpuView.lastUsed = m_frame;
    m_residentBytes += gpuView.bytes;
    m_gpuViews[size_t(view)] = std::move(gpuView);
    m_relabelled[size_t(view)] = false;  // uploaded from the current labels
    return {};
}

Status SelectiveRenderer::setViewLabels(uint32_t view, std::span<const uint8_t> labels) {
    if (view >= m_views.size())
        return makeError("{}: no view {} (the package has {})", m_reader->name(), view,
                         m_views.size());
    // The stored count, for a view not decoded yet (the LABELS chunk is small).
    size_t stored = 0;
    if (!m_loader->get(int(view))) {
        TESSERA_TRY(auto packageLabels, m_reader->labels(view));
        stored = packageLabels.size();
    }
    TESSERA_CHECK(m_loader->setLabels(int(view), labels, stored));
    m_relabelled[view] = true;
    return {};
}

Status SelectiveRenderer::refreshRelabelled(VkCommandBuffer cmd) {
    for (size_t v = 0; v < m_gpuViews.size(); ++v) {
        if (!m_relabelled[v]) continue;
        m_relabelled[v] = false;
        if (!m_gpuViews[v]) continue;  // uploaded from the new labels when it is needed
        auto data = m_loader->get(int(v));
        if (!data) continue;
        m_residentBytes -= m_gpuViews[v]->bytes;
        TESSERA_CHECK(replaceQuads(m_device, *m_staging, cmd, *data, *m_pipelines, *m_gpuViews[v]));
        m_residentBytes += m_gpuViews[v]->bytes;
    }
    return {};
}

Status SelectiveRenderer::checkNoFailedView() const {
    if (m_loader->failureCount() == 0) return {};
    const std::vector<std::string> failures = m_loader->failures();
    if (failures.empty()) return {};
    const std::string& failure = failures.front();
    if (failure.rfind(m_reader->name(), 0) == 0) return makeError("corrupt package: {}", failure);
    return makeError("corrupt package: {}: {}", m_reader->name(), failure);
}

Status SelectiveRenderer::waitForViews(const ibr::Camera& camera) {
    const std::vector<int> needed = m_chooser.rankAll(camera, m_options.viewsPerFrame);
    m_loader->wait(needed);
    TESSERA_CHECK(checkNoFailedView());
    std::vector<int> missing;
    uint64_t bytes = 0;
    for (int v : needed)
        if (!m_gpuViews[size_t(v)]) {
            missing.push_back(v);
            bytes += gpuBytesOf(*m_loader->get(v));
        }
    if (missing.empty()) return {};
    // Whatever fits: with a tiny budget the nearest views come first.
    TESSERA_TRY(auto staging, vk::StagingRing::create(m_device, bytes + (1 << 16)));
    staging.beginFrame(0);
    return vk::submitOnce(m_device, [&](VkCommandBuffer cmd) -> Status {
        for (int v : missing) {
            if (!makeRoom(gpuBytesOf(*m_loader->get(v)), needed)) break;
            TESSERA_CHECK(upload(cmd, staging, v));
        }
        return {};
    });
}

Status SelectiveRenderer::ensureTargets(VkExtent2D extent) {
    if (m_targets && m_targets->extent.width == extent.width &&
        m_targets->extent.height == extent.height)
        return {};
    m_targets.reset();
    TESSERA_TRY(m_targets, FrameTargets::create(m_device, extent, m_options.viewsPerFrame, *m_pipelines,
                                                m_uniforms));
    return {};
}

void SelectiveRenderer::readTimer(uint32_t slot) {
    if (m_slotPixels[slot] > 0 &&
        vk::invalidateMapped(m_device, m_holeCounters[slot].allocation).ok()) {
        uint32_t holes = 0;
        std::memcpy(&holes, m_holeCounters[slot].mapped(), sizeof(holes));
        m_stats.holeFraction = double(holes) / double(m_slotPixels[slot]);
    }
    auto times = m_timer->read(slot);
    if (!times) return;
    auto ms = [&](uint32_t pass) { return (*times)[pass].value_or(0.0); };
    m_stats.gpuLayersMs = ms(kTimerLayers);
    m_stats.gpuWarpSolveMs = ms(kTimerWarpSolve);
    m_stats.gpuBlendMs = ms(kTimerBlend);
    m_stats.gpuHoleFillMs = ms(kTimerFill);
    m_stats.gpuTotalMs = ms(kTimerTotal);
    auto fragments = m_fragments->read(slot);
    if (!fragments) return;
    m_stats.fragmentsCounted = m_fragments->supported();
    m_stats.fragmentLayers = 0;
    for (size_t i = 0; i < kMaxViewsPerFrame; ++i) {
        if ((*fragments)[fragmentsPlanar(i)]) ++m_stats.fragmentLayers;
        m_stats.planarFragments[i] = (*fragments)[fragmentsPlanar(i)].value_or(0);
        m_stats.warpFragments[i] = (*fragments)[fragmentsWarp(i)].value_or(0);
    }
    m_stats.blendFragments = (*fragments)[kFragmentsBlend].value_or(0);
    m_stats.fragmentPixels = m_slotPixels[slot];
}

Status SelectiveRenderer::recordFrame(VkCommandBuffer cmd, const ibr::Camera& camera,
                                      const RenderSettings& settings) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    if (camera.width() <= 0 || camera.height() <= 0 || camera.width() > 16384 ||
        camera.height() > 16384)
        return makeError("renderer: bad output size {}x{}", camera.width(), camera.height());
    const uint32_t slot = uint32_t(m_frame % m_device.framesInFlight());
    ++m_frame;
    // The caller's frame ring waited for this slot's fence: its resources are free again.
    readTimer(slot);
    m_staging->beginFrame(slot);
    TESSERA_CHECK(ensureTargets({uint32_t(camera.width()), uint32_t(camera.height())}));
    TESSERA_CHECK(refreshRelabelled(cmd));

    prefetch(camera);
    // A view that does not decode is corrupt input: the frame fails rather than quietly
    // drawing without it.
    TESSERA_CHECK(checkNoFailedView());
    std::vector<int> resident;
    const std::vector<int> wanted = m_chooser.rankAll(camera, m_options.viewsPerFrame);
    int uploads = 0;
    for (int v : wanted) {
        if (uploads >= kUploadsPerFrame || m_gpuViews[size_t(v)] || !m_loader->get(v)) continue;
        if (!makeRoom(gpuBytesOf(*m_loader->get(v)), wanted)) break;
        TESSERA_CHECK(upload(cmd, *m_staging, v));
        ++uploads;
    }
    for (size_t v = 0; v < m_gpuViews.size(); ++v)
        if (m_gpuViews[v]) resident.push_back(int(v));
    const std::vector<int> chosen = m_chooser.rank(camera, resident, m_options.viewsPerFrame);
    for (int v : chosen) m_gpuViews[size_t(v)]->lastUsed = m_frame;
    // Decoded views beyond the host budget go, but never one this frame wants or the GPU holds.
    std::vector<int> keep = resident;
    keep.insert(keep.end(), wanted.begin(), wanted.end());
    m_loader->trim(keep);
    const auto selected = Clock::now();

    m_stats.viewsUsed.fill(-1);
    for (size_t i = 0; i < chosen.size() && i < m_stats.viewsUsed.size(); ++i) m_stats.viewsUsed[i] = chosen[i];
    TESSERA_CHECK(record(cmd, slot, camera, settings, chosen));

    m_stats.cpuSelectMs = std::chrono::duration<double, std::milli>(selected - start).count();
    m_stats.cpuRecordMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count() -
                          m_stats.cpuSelectMs - m_stats.cpuWarpSolveMs;
    m_stats.residentViews = int(resident.size());
    m_stats.pendingLoads = m_loader->pending();
    m_stats.failedViews = m_loader->failureCount();
    m_stats.decodedViews = m_loader->decodedViews();
    m_stats.hostBytesResident = m_loader->hostBytes();
    m_stats.viewsDecoded = m_loader->decodesDone();
    m_stats.gpuBytesResident = m_residentBytes;
    return {};
}

Result<std::vector<std::array<float, 2>>> SelectiveRenderer::lastWarpVertices(int layer) {
    if (layer < 0 || layer >= gpu::kMaxLayers) return makeError("renderer: no layer {}", layer);
    const WarpBatch& b = m_lastWarp[size_t(layer)];
    std::vector<WarpVertex> vertices(b.count);
    if (b.count > 0 && b.onDevice) {
        if (b.view < 0 || !m_gpuViews[size_t(b.view)])
            return makeError("renderer: layer {}: its view is no longer resident", layer);
        TESSERA_VK_CHECK(vkQueueWaitIdle, m_device.queue());
        TESSERA_TRY(auto bytes, vk::readbackBuffer(m_device, m_gpuViews[size_t(b.view)]->warpOutput,
                                                   0, b.count * sizeof(WarpVertex)));
        std::memcpy(vertices.data(), bytes.data(), bytes.size());
    } else if (b.count > 0) {
        TESSERA_VK_CHECK(vkQueueWaitIdle, m_device.queue());
        TESSERA_CHECK(vk::invalidateMapped(m_device, m_warpVertices[b.slot].allocation));
        std::memcpy(vertices.data(),
                    static_cast<const WarpVertex*>(m_warpVertices[b.slot].mapped()) + b.first,
                    b.count * sizeof(WarpVertex));
    }
    std::vector<std::array<float, 2>> out;
    for (const WarpVertex& v : vertices)
        if (v.depth > 0) out.push_back({v.novel[0], v.novel[1]});  // 0: not drawn (device)
    return out;
}

Result<std::vector<uint8_t>> SelectiveRenderer::renderToPixels(const ibr::Camera& camera,
                                                               const RenderSettings& settings) {
    // Frames recorded through the caller's ring may still use this frame's slot.
    TESSERA_VK_CHECK(vkQueueWaitIdle, m_device.queue());
    TESSERA_CHECK(waitForViews(camera));
    TESSERA_CHECK(vk::submitOnce(m_device, [&](VkCommandBuffer cmd) -> Status {
        return recordFrame(cmd, camera, settings);
    }));
    // The frame has finished: its timestamps can be read now.
    readTimer(uint32_t((m_frame - 1) % m_device.framesInFlight()));
    return vk::readbackImage(m_device, m_targets->output, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

}  // namespace tessera::renderer
