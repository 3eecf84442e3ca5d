// Recording one frame: uniforms, SWARP solve, the layer passes (planar batches, then warp
// batches), the blend (a full-screen draw), pull-push hole filling (compute), and the
// output's final layout.
#include <algorithm>
#include <chrono>
#include <cstring>

#include "SelectiveRenderer.h"
#include "WarpDispatch.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/OffscreenTarget.h"
#include "tessera/vulkan/Pipelines.h"

namespace tessera::renderer {
namespace {

// The compute shaders' workgroups are kFillTile x kFillTile.
uint32_t groups(uint32_t n) { return (n + gpu::kFillTile - 1) / gpu::kFillTile; }

const vk::StageAccess kComputeUse{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                  VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
const vk::StageAccess kTransferWrite{VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT};

void computeBarrier(VkCommandBuffer cmd) {
    vk::memoryBarrier(cmd,
                      {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT},
                      {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT});
}

// RenderSettings::confidenceFill, where it applies.
bool confidenceFill(const RenderSettings& s) { return s.confidenceWeights && s.confidenceFill; }

// Whether any pixel can be translucent over the fill: unfilled renders then still run it.
bool translucentPixels(const RenderSettings& s) { return confidenceFill(s) || s.agreementFill; }

}  // namespace

Result<std::vector<std::shared_ptr<const ViewData>>> SelectiveRenderer::writeUniforms(
    uint32_t slot, const ibr::Camera& camera, const RenderSettings& settings, const std::vector<int>& chosen) {
    const FrameTargets& t = *m_targets;
    const VkExtent2D extent = t.extent;
    std::vector<std::shared_ptr<const ViewData>> data;
    std::vector<const ViewData*> layers;
    std::vector<std::array<float, 3>> exposures;
    for (int v : chosen) {
        data.push_back(m_loader->get(v));
        layers.push_back(data.back().get());
        exposures.push_back(m_views[size_t(v)].exposure);
    }
    const gpu::FrameUniforms u = frameUniforms(camera, extent.width, extent.height, m_chooser.spacing(),
                                               settings, layers, exposures);
    m_stats.superpixelsDrawn = planarSuperpixelsDrawn(layers, settings.mode);
    std::memcpy(m_uniforms[slot].mapped(), &u, sizeof(u));
    // The blend's view depth images: this slot's set, free as its uniform buffer is.
    {
        std::array<VkDescriptorImageInfo, gpu::kMaxLayers> images{};
        for (size_t i = 0; i < images.size(); ++i)
            images[i] = {VK_NULL_HANDLE,
                         i < chosen.size() ? m_gpuViews[size_t(chosen[i])]->depthImage.view.get()
                                           : t.noViewDepth.view.get(),
                         VK_IMAGE_LAYOUT_GENERAL};
        const auto write = vk::imageWrite(t.blendSets[slot], 3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                          images.data(), gpu::kMaxLayers);
        vkUpdateDescriptorSets(m_device.handle(), 1, &write, 0, nullptr);
    }
    TESSERA_CHECK(vk::flushMapped(m_device, m_uniforms[slot].allocation));
    return data;
}

Status SelectiveRenderer::prepareWarps(uint32_t slot, const ibr::Camera& camera, const RenderSettings& settings,
                                       const std::vector<int>& chosen, FrameLayers& layers) {
    // SWARP: on the device (recorded later; each layer draws its view's whole triangle list,
    // counting the superpixels given to the solve), or the CPU reference on worker threads,
    // one vertex range per layer.
    using Clock = std::chrono::steady_clock;
    const size_t mode = size_t(settings.mode);
    const auto& data = layers.data;
    auto& first = layers.first;
    auto& count = layers.count;
    const auto solveStart = Clock::now();
    std::vector<WarpVertex> vertices;
    if (settings.warpSolve == WarpSolve::Device && !m_deviceWarp)
        return makeError("renderer: the frame asks for the SWARP solve on the device, but the "
                         "renderer was opened to solve on the CPU (RendererOptions::warpSolve)");
    const bool warpOnDevice =
        m_deviceWarp && (settings.warpSolve == WarpSolve::Device ||
                         (settings.warpSolve == WarpSolve::Auto && !m_cpuDevice));
    layers.warpOnDevice = warpOnDevice;
    for (size_t i = 0; i < data.size(); ++i) {
        if (warpOnDevice) {
            count[i] = data[i]->modes[mode].warpVertexCount;
            m_stats.superpixelsDrawn[2] += data[i]->modes[mode].warpDrawCount;
            continue;
        }
        first[i] = uint32_t(vertices.size());
        m_stats.superpixelsDrawn[2] +=
            solveWarps(*data[i], data[i]->modes[mode].warps, camera, vertices);
        count[i] = uint32_t(vertices.size()) - first[i];
    }
    for (size_t i = 0; i < m_lastWarp.size(); ++i)
        m_lastWarp[i] = i < data.size() ? WarpBatch{warpOnDevice, chosen[i], slot, first[i],
                                                    count[i]}
                                        : WarpBatch{};
    m_stats.cpuWarpSolveMs =
        std::chrono::duration<double, std::milli>(Clock::now() - solveStart).count();
    vk::Buffer& vb = m_warpVertices[slot];
    const VkDeviceSize vbBytes = std::max<VkDeviceSize>(vertices.size() * sizeof(WarpVertex), 1024);
    if (!vb.buffer || vb.size < vbBytes) {
        vb = {};  // retired: an earlier frame of this slot has finished with it
        TESSERA_TRY(vb, vk::createBuffer(m_device, vbBytes * 3 / 2, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                         vk::MemoryUsage::Upload, "warp vertices"));
    }
    if (!vertices.empty()) {
        std::memcpy(vb.mapped(), vertices.data(), vertices.size() * sizeof(WarpVertex));
        TESSERA_CHECK(vk::flushMapped(m_device, vb.allocation));
    }
    return {};
}

void SelectiveRenderer::recordFrameStart(VkCommandBuffer cmd, uint32_t slot) {
    FrameTargets& t = *m_targets;
    m_timer->beginFrame(cmd, slot);
    m_fragments->beginFrame(cmd, slot);
    m_timer->begin(cmd, kTimerTotal);
    // The level chain and the output: first use, or last frame's compute / sampling done.
    if (!t.initialised) {
        for (const auto& level : t.levels)
            vk::transitionImage(cmd, level.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                                VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
        vk::transitionImage(cmd, t.output.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                            VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
        vk::transitionImage(cmd, t.noViewDepth.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                            VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL);
        t.initialised = true;
    } else {
        computeBarrier(cmd);
        vk::imageBarrier(cmd, t.output.get(), VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                         {VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                              VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                          0},
                         {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT});
    }
}

void SelectiveRenderer::recordLayers(VkCommandBuffer cmd, uint32_t slot, size_t mode,
                                     const std::vector<int>& chosen, const FrameLayers& layers) {
    // Every layer in one render pass each: cleared (the blend samples all of them), its
    // planar batches, then its warp batch over what they drew. One pass per layer, not one
    // for the planar and another for the warp batches: each pass loads and stores the
    // layer's attachments, which is a large share of a frame on a CPU device (lavapipe).
    const RendererPipelines& p = *m_pipelines;
    const FrameTargets& t = *m_targets;
    const VkExtent2D extent = t.extent;
    const auto& data = layers.data;
    std::array<VkClearValue, 3> clears{};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderArea = {{0, 0}, extent};
    m_timer->begin(cmd, kTimerLayers);
    for (size_t i = 0; i < t.layers.size(); ++i) {
        begin.renderPass = p.clearPass.get();
        begin.framebuffer = t.layers[i].framebuffer.get();
        begin.clearValueCount = 3;
        begin.pClearValues = clears.data();
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        if (i < data.size()) {
            m_fragments->begin(cmd, fragmentsPlanar(i));
            vk::setViewportAndScissor(cmd, extent);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.planar.get());
            const std::array sets{m_frameSets[slot], m_gpuViews[size_t(chosen[i])]->set};
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layerLayout.get(), 0,
                                    2, sets.data(), 0, nullptr);
            const ModeBatches& b = data[i]->modes[mode];
            // The label code (alpha = code / 4 in the layer) is the label + 1.
            const std::array<std::array<uint32_t, 3>, 3> batches{
                {{b.fplanFirst, b.fplanCount, 1}, {b.planFirst, b.planCount, 2}, {b.meshFirst, b.meshCount, 4}}};
            for (const auto& [firstQuad, quads, label] : batches) {
                if (quads == 0) continue;
                gpu::LayerPush push{{uint32_t(i), firstQuad, label, 0}};
                vkCmdPushConstants(cmd, p.layerLayout.get(),
                                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof(push), &push);
                vkCmdDraw(cmd, quads * 6, 1, 0, 0);
            }
            m_fragments->end(cmd, fragmentsPlanar(i));
            if (layers.count[i] > 0) {
                m_fragments->begin(cmd, fragmentsWarp(i));
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.warp.get());
                const VkBuffer buffer = layers.warpOnDevice ? m_gpuViews[size_t(chosen[i])]->warpOutput.get()
                                                            : m_warpVertices[slot].get();
                const VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
                gpu::LayerPush push{{uint32_t(i), 0, 3, 0}};
                vkCmdPushConstants(cmd, p.layerLayout.get(),
                                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof(push), &push);
                vkCmdDraw(cmd, layers.count[i], 1, layers.first[i], 0);
                m_fragments->end(cmd, fragmentsWarp(i));
            }
        }
        vkCmdEndRenderPass(cmd);
    }
    m_timer->end(cmd, kTimerLayers);
}

void SelectiveRenderer::recordHoleTilesReset(VkCommandBuffer cmd) {
    // The hole tile list: an empty dispatch of 1x1 groups, no hole counted, no tile flagged
    // (after the last frame's output fill read them).
    const FrameTargets& t = *m_targets;
    vk::bufferBarrier(cmd, t.holeTiles.get(),
                      {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT |
                           VK_PIPELINE_STAGE_TRANSFER_BIT,
                       0},
                      kTransferWrite);
    const std::array<uint32_t, gpu::kHoleTilesHeaderWords> header{0, 1, 1, 0};
    vkCmdUpdateBuffer(cmd, t.holeTiles.get(), 0, sizeof(header), header.data());
    vkCmdFillBuffer(cmd, t.holeTiles.get(), sizeof(header), VkDeviceSize(t.tileCount) * 4, 0);
    vk::bufferBarrier(cmd, t.holeTiles.get(), kTransferWrite, kComputeUse);
}

void SelectiveRenderer::recordBlend(VkCommandBuffer cmd, uint32_t slot, size_t layerCount) {
    // Blend: a full-screen triangle into the output.
    const RendererPipelines& p = *m_pipelines;
    const FrameTargets& t = *m_targets;
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderArea = {{0, 0}, t.extent};
    begin.renderPass = p.outputPass.get();
    begin.framebuffer = t.outputFramebuffer.get();
    begin.clearValueCount = 0;
    begin.pClearValues = nullptr;
    m_timer->begin(cmd, kTimerBlend);
    m_fragments->begin(cmd, kFragmentsBlend);
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vk::setViewportAndScissor(cmd, t.extent);
    // Frames of up to 4 layers (the default) take the blend compiled for 4.
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      layerCount <= 4 ? p.blend4.get() : p.blend.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.blendLayout.get(), 0, 1,
                            &t.blendSets[slot], 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
    m_fragments->end(cmd, kFragmentsBlend);
    m_timer->end(cmd, kTimerBlend);
}

void SelectiveRenderer::recordFill(VkCommandBuffer cmd, uint32_t slot, const RenderSettings& settings) {
    // Pull-push: pull level 0 from the output (counting the holes and flagging their tiles,
    // also when they are not filled) and up the levels, push down to level 0, then fill the
    // output's holes and its translucent pixels (confidence and agreement). Unfilled renders still
    // take the fill's share of their translucent pixels, so that their covered pixels are the
    // filled render's.
    const RendererPipelines& p = *m_pipelines;
    const FrameTargets& t = *m_targets;
    m_timer->begin(cmd, kTimerFill);
    auto bind = [&](const vk::Owned<VkPipeline>& pipeline, VkDescriptorSet set) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.fillLayout.get(), 0, 1,
                                &set, 0, nullptr);
    };
    auto dispatch = [&](const vk::Owned<VkPipeline>& pipeline, VkDescriptorSet set,
                        VkExtent2D size) {
        bind(pipeline, set);
        vkCmdDispatch(cmd, groups(size.width), groups(size.height), 1);
        computeBarrier(cmd);
    };
    const size_t levels = t.levels.size();
    dispatch(p.fillPullOutput, t.outputFillSet, t.levels[0].desc.extent);
    if (settings.fillHoles || translucentPixels(settings)) {
        for (size_t i = 0; i + 1 < levels; ++i)
            dispatch(p.fillPull, t.fillSets[i], t.levels[i + 1].desc.extent);
        for (size_t i = levels - 1; i-- > 0;)
            dispatch(p.fillPush, t.fillSets[i], t.levels[i].desc.extent);
        // The output's holes: the flagged tiles listed, one workgroup per listed tile.
        bind(p.fillListTiles, t.outputFillSet);
        vkCmdDispatch(cmd, (t.tileCount + gpu::kFillTile * gpu::kFillTile - 1) /
                               (gpu::kFillTile * gpu::kFillTile), 1, 1);
        vk::bufferBarrier(cmd, t.holeTiles.get(),
                          {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT},
                          {VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                           VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_SHADER_READ_BIT});
        bind(p.fillOutput, t.outputFillSet);
        const gpu::FillPush push{settings.fillHoles ? 1u : 0u, 0u, 0u, 0u};
        vkCmdPushConstants(cmd, p.fillLayout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
        vkCmdDispatchIndirect(cmd, t.holeTiles.get(), 0);
        computeBarrier(cmd);
    }
    // The hole count (the list's header word 3) for the host, in this slot's counter.
    m_slotPixels[slot] = uint64_t(t.extent.width) * t.extent.height;
    vk::bufferBarrier(cmd, t.holeTiles.get(),
                      {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT},
                      {VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT});
    const VkBufferCopy holeCount{3 * sizeof(uint32_t), 0, sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, t.holeTiles.get(), m_holeCounters[slot].get(), 1, &holeCount);
    vk::bufferBarrier(cmd, m_holeCounters[slot].get(), kTransferWrite,
                      {VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT});
    m_timer->end(cmd, kTimerFill);
    vk::imageBarrier(cmd, t.output.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT},
                     {VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT |
                          VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT});
}

Status SelectiveRenderer::record(VkCommandBuffer cmd, uint32_t slot, const ibr::Camera& camera,
                                 const RenderSettings& settings, const std::vector<int>& chosen) {
    const size_t mode = size_t(settings.mode);
    FrameLayers layers;
    TESSERA_TRY(layers.data, writeUniforms(slot, camera, settings, chosen));
    TESSERA_CHECK(prepareWarps(slot, camera, settings, chosen, layers));
    recordFrameStart(cmd, slot);
    m_timer->begin(cmd, kTimerWarpSolve);
    if (layers.warpOnDevice) {
        warpSolveBarrierBefore(cmd);
        for (size_t i = 0; i < layers.data.size(); ++i)
            recordWarpSolve(cmd, *m_pipelines, *m_gpuViews[size_t(chosen[i])], *layers.data[i],
                            layers.data[i]->modes[mode], camera);
        warpSolveBarrierAfter(cmd);
    }
    m_timer->end(cmd, kTimerWarpSolve);
    recordLayers(cmd, slot, mode, chosen, layers);
    recordHoleTilesReset(cmd);
    recordBlend(cmd, slot, layers.data.size());
    recordFill(cmd, slot, settings);
    m_timer->end(cmd, kTimerTotal);
    return {};
}

}  // namespace tessera::renderer
