#include "GpuView.h"

#include <algorithm>
#include <array>
#include <span>

#include <fmt/format.h>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Pipelines.h"

namespace tessera::renderer {

uint64_t gpuBytesOf(const ViewData& view) {
    const WarpGpuData& g = view.warpGpu;
    const uint64_t warp = g.headers.size() * sizeof(gpu::WarpHeader) +
                          g.samples.size() * (sizeof(gpu::WarpSampleRecord) + 16) +
                          g.vertices.size() * (sizeof(gpu::WarpVertexRecord) + 16) +
                          g.triangles.size() * sizeof(gpu::uvec4) +
                          g.operatorWeights.size() * sizeof(float) +
                          view.warpDraws.size() * sizeof(gpu::uvec4) +
                          uint64_t(g.outputVertices) * sizeof(WarpVertex);
    return uint64_t(view.width) * view.height * 8 + view.quads.size() * sizeof(gpu::QuadRecord) +
           view.depthImage.nearest.size() * sizeof(float) + warp;
}

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
constexpr vk::StageAccess kComputeRead{VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                       VK_ACCESS_SHADER_READ_BIT};

// A device-local storage buffer (at least 16 bytes: none is empty) holding `records`.
template <class T>
Result<vk::Buffer> recordBuffer(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                                const std::vector<T>& records, const std::string& name) {
    const VkDeviceSize bytes = std::max<VkDeviceSize>(records.size() * sizeof(T), 16);
    TESSERA_TRY(auto buffer, vk::createBuffer(device, bytes, kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              vk::MemoryUsage::GpuOnly, name));
    if (!records.empty())
        TESSERA_CHECK(staging.uploadBuffer(cmd, buffer, 0, std::as_bytes(std::span(records)),
                                           kComputeRead));
    return buffer;
}

// A storage image holding `texels`, left in GENERAL for the shaders that load it.
Result<vk::Image> storageImage(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                               VkExtent2D extent, VkFormat format, std::span<const std::byte> texels,
                               const std::string& name) {
    TESSERA_TRY(auto image, vk::createImage(device,
                                            {extent, format,
                                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                             VK_IMAGE_ASPECT_COLOR_BIT, 1},
                                            name));
    TESSERA_CHECK(staging.uploadImage(cmd, image, texels, VK_IMAGE_LAYOUT_UNDEFINED,
                                      VK_IMAGE_LAYOUT_GENERAL));
    return image;
}

// The device solve's fixed buffers: records, scratch and the output triangle list.
Status createWarpBuffers(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                         const ViewData& view, GpuView& gpu) {
    const std::string name = fmt::format("view {} warp ", view.index);
    const WarpGpuData& g = view.warpGpu;
    TESSERA_TRY(gpu.warpHeaders, recordBuffer(device, staging, cmd, g.headers, name + "headers"));
    TESSERA_TRY(gpu.warpSamples, recordBuffer(device, staging, cmd, g.samples, name + "samples"));
    TESSERA_TRY(gpu.warpVertices, recordBuffer(device, staging, cmd, g.vertices, name + "vertices"));
    TESSERA_TRY(gpu.warpTriangles,
                recordBuffer(device, staging, cmd, g.triangles, name + "triangles"));
    TESSERA_TRY(gpu.warpOperator,
                recordBuffer(device, staging, cmd, g.operatorWeights, name + "operator"));
    TESSERA_TRY(gpu.warpSampleScratch,
                vk::createBuffer(device, std::max<VkDeviceSize>(g.samples.size() * 16, 16), kStorage,
                                 vk::MemoryUsage::GpuOnly, name + "sample scratch"));
    TESSERA_TRY(gpu.warpVertexScratch,
                vk::createBuffer(device, std::max<VkDeviceSize>(g.vertices.size() * 16, 16), kStorage,
                                 vk::MemoryUsage::GpuOnly, name + "vertex scratch"));
    TESSERA_TRY(gpu.warpOutput,
                vk::createBuffer(device,
                                 std::max<VkDeviceSize>(g.outputVertices * sizeof(WarpVertex), 24),
                                 kStorage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 vk::MemoryUsage::GpuOnly, name + "output"));
    return {};
}

// The quad buffer and the descriptor set over the image, labels and quads.
Status createQuadsAndSet(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                         const ViewData& view, const RendererPipelines& pipelines, GpuView& gpu) {
    const std::string name = fmt::format("view {}", view.index);
    const VkDeviceSize quadBytes = view.quads.size() * sizeof(gpu::QuadRecord);
    TESSERA_TRY(gpu.quads, vk::createBuffer(device, quadBytes,
                                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                            vk::MemoryUsage::GpuOnly, name + " quads"));
    TESSERA_CHECK(staging.uploadBuffer(
        cmd, gpu.quads, 0, std::as_bytes(std::span(view.quads)),
        {VK_PIPELINE_STAGE_VERTEX_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT}));

    TESSERA_TRY(gpu.warpDraws, recordBuffer(device, staging, cmd, view.warpDraws, name + " warp draws"));

    const std::array sizes{VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                           VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1},
                           VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1 + 9}};
    TESSERA_TRY(gpu.pool, vk::createDescriptorPool(device, 2, sizes, name + " descriptors"));
    TESSERA_TRY(gpu.set, vk::allocateDescriptorSet(device, gpu.pool.get(), pipelines.viewSet.get()));
    TESSERA_TRY(gpu.warpSet,
                vk::allocateDescriptorSet(device, gpu.pool.get(), pipelines.warpSolveSet.get()));
    const std::array<const vk::Buffer*, 9> warpBuffers{
        &gpu.warpHeaders, &gpu.warpSamples,       &gpu.warpVertices,
        &gpu.warpTriangles, &gpu.warpOperator,    &gpu.warpDraws,
        &gpu.warpSampleScratch, &gpu.warpVertexScratch, &gpu.warpOutput};
    std::array<VkDescriptorBufferInfo, 9> warpInfos{};
    std::array<VkWriteDescriptorSet, 9> warpWrites{};
    for (size_t b = 0; b < warpBuffers.size(); ++b) {
        warpInfos[b] = {warpBuffers[b]->get(), 0, VK_WHOLE_SIZE};
        warpWrites[b] = vk::bufferWrite(gpu.warpSet, uint32_t(b), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                        &warpInfos[b]);
    }
    vkUpdateDescriptorSets(device.handle(), uint32_t(warpWrites.size()), warpWrites.data(), 0,
                           nullptr);
    const VkDescriptorImageInfo images[2] = {
        {pipelines.linearSampler.get(), gpu.image.view.get(),
         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {VK_NULL_HANDLE, gpu.labels.view.get(), VK_IMAGE_LAYOUT_GENERAL}};
    const VkDescriptorBufferInfo buffer{gpu.quads.get(), 0, VK_WHOLE_SIZE};
    const std::array writes{
        vk::imageWrite(gpu.set, 0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[0]),
        vk::imageWrite(gpu.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &images[1]),
        vk::bufferWrite(gpu.set, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &buffer)};
    vkUpdateDescriptorSets(device.handle(), uint32_t(writes.size()), writes.data(), 0, nullptr);
    gpu.bytes = gpu.image.allocation.size + gpu.labels.allocation.size + gpu.quads.allocation.size +
                gpu.depthImage.allocation.size;
    for (const vk::Buffer* b : warpBuffers) gpu.bytes += b->allocation.size;
    return {};
}

}  // namespace

Status replaceQuads(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                    const ViewData& view, const RendererPipelines& pipelines, GpuView& gpu) {
    // The set goes before its pool, the pool and buffer into the device's retirement queue.
    gpu.set = VK_NULL_HANDLE;
    gpu.warpSet = VK_NULL_HANDLE;
    gpu.pool = {};
    gpu.quads = {};
    gpu.warpDraws = {};
    return createQuadsAndSet(device, staging, cmd, view, pipelines, gpu);
}

Result<GpuView> uploadView(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                           const ViewData& view, const RendererPipelines& pipelines) {
    GpuView gpu;
    const std::string name = fmt::format("view {}", view.index);
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    TESSERA_TRY(gpu.image, vk::createImage(device,
                                           {{view.width, view.height}, VK_FORMAT_R8G8B8A8_UNORM,
                                            usage, VK_IMAGE_ASPECT_COLOR_BIT, 1},
                                           name + " image"));
    TESSERA_CHECK(staging.uploadImage(cmd, gpu.image, std::as_bytes(std::span(view.rgba)),
                                      VK_IMAGE_LAYOUT_UNDEFINED,
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    // The label map is a storage image: the mask test reads it for every layer fragment, and
    // on lavapipe an imageLoad costs a fraction of a texelFetch through a sampler, which the
    // planar and warp passes feel. The colour keeps its linear sampler:
    // four imageLoads and a hand-written bilinear were no faster. Per pixel it holds the
    // superpixel and the one whose seam fill fringe holds the pixel (SeamFill.h), interleaved,
    // so that the layer fragment's mask test stays one load.
    const std::vector<uint32_t> labels = labelTexels(view);
    TESSERA_TRY(gpu.labels, storageImage(device, staging, cmd, {view.width, view.height},
                                         VK_FORMAT_R32G32_UINT, std::as_bytes(std::span(labels)),
                                         name + " labels"));
    const ViewDepthImage& d = view.depthImage;
    TESSERA_TRY(gpu.depthImage, storageImage(device, staging, cmd, {d.width, d.height},
                                             VK_FORMAT_R32_SFLOAT, std::as_bytes(std::span(d.nearest)),
                                             name + " depth image"));
    TESSERA_CHECK(createWarpBuffers(device, staging, cmd, view, gpu));
    TESSERA_CHECK(createQuadsAndSet(device, staging, cmd, view, pipelines, gpu));
    return gpu;
}

}  // namespace tessera::renderer
