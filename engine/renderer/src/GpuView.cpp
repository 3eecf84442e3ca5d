#include "GpuView.h"

#include <array>
#include <span>

#include <fmt/format.h>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Pipelines.h"

namespace tessera::renderer {

uint64_t gpuBytesOf(const ViewData& view) {
    return uint64_t(view.width) * view.height * 8 + view.quads.size() * sizeof(gpu::QuadRecord);
}

namespace {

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

    const std::array sizes{VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                           VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1},
                           VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
    TESSERA_TRY(gpu.pool, vk::createDescriptorPool(device, 1, sizes, name + " descriptors"));
    TESSERA_TRY(gpu.set, vk::allocateDescriptorSet(device, gpu.pool.get(), pipelines.viewSet.get()));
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
    gpu.bytes = gpu.image.allocation.size + gpu.labels.allocation.size + gpu.quads.allocation.size;
    return {};
}

}  // namespace

Status replaceQuads(vk::Device& device, vk::StagingRing& staging, VkCommandBuffer cmd,
                    const ViewData& view, const RendererPipelines& pipelines, GpuView& gpu) {
    // The set goes before its pool, the pool and buffer into the device's retirement queue.
    gpu.set = VK_NULL_HANDLE;
    gpu.pool = {};
    gpu.quads = {};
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
    // The label map is a storage image: the mask test reads it for every layer fragment, and
    // on lavapipe an imageLoad costs a fraction of a texelFetch through a sampler (the planar
    // and warp passes took 12-15 % less at 1280x720). The colour keeps its linear sampler:
    // four imageLoads and a hand-written bilinear were no faster.
    TESSERA_TRY(gpu.labels, vk::createImage(device,
                                            {{view.width, view.height}, VK_FORMAT_R32_UINT,
                                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                             VK_IMAGE_ASPECT_COLOR_BIT, 1},
                                            name + " labels"));
    TESSERA_CHECK(staging.uploadImage(cmd, gpu.image, std::as_bytes(std::span(view.rgba)),
                                      VK_IMAGE_LAYOUT_UNDEFINED,
                                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    TESSERA_CHECK(staging.uploadImage(cmd, gpu.labels, std::as_bytes(std::span(view.labelIds)),
                                      VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL));
    TESSERA_CHECK(createQuadsAndSet(device, staging, cmd, view, pipelines, gpu));
    return gpu;
}

}  // namespace tessera::renderer
