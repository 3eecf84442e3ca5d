#pragma once
// One input view resident on the GPU: its image, label map (R32UI), quad records and the
// descriptor set the layer passes bind. Uploaded through the frame's staging ring.

#include <cstdint>

#include "RendererPipelines.h"
#include "FrameCore.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/StagingRing.h"

namespace tessera::renderer {

struct GpuView {
    vk::Image image, labels;
    vk::Image depthImage;  // ViewData::depthImage (R32F, GENERAL): the blend reads it
    vk::Buffer quads;
    vk::Owned<VkDescriptorPool> pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    // The device SWARP solve (WarpGpuData, warp_solve.comp): the records, fixed at load; the
    // draw lists (they follow the labels, as the quads); scratch; the triangle list the warp
    // batches draw (every warp's range, the largest mode's batch).
    vk::Buffer warpHeaders, warpSamples, warpVertices, warpTriangles, warpOperator;
    vk::Buffer warpDraws, warpSampleScratch, warpVertexScratch, warpOutput;
    VkDescriptorSet warpSet = VK_NULL_HANDLE;  // from `pool`
    uint64_t bytes = 0;
    uint64_t lastUsed = 0;  // frame counter, for LRU eviction
};

// The device bytes uploadView() will allocate for `view` (the budget check before it).
uint64_t gpuBytesOf(const ViewData& view);

// After new labels (the quad records changed): a new quad buffer and descriptor set, the
// old ones retired (frames in flight still read them). Records the upload into `cmd`.
Status replaceQuads(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                    const ViewData& view, const RendererPipelines& pipelines, GpuView& gpu);

Result<GpuView> uploadView(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                           const ViewData& view, const RendererPipelines& pipelines);

}  // namespace tessera::renderer
