#include "FrameTargets.h"

#include <algorithm>

#include <fmt/format.h>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Pipelines.h"
#include "tessera/vulkan/RenderPass.h"

namespace tessera::renderer {
Result<FrameTargets> FrameTargets::create(vk::Device& device, VkExtent2D extent, int layerCount,
                                          const RendererPipelines& pipelines,
                                          const std::vector<vk::Buffer>& uniforms) {
    FrameTargets t;
    t.extent = extent;
    t.layers.resize(size_t(std::clamp(layerCount, 1, gpu::kMaxLayers)));
    const VkImageUsageFlags attachment =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    for (size_t i = 0; i < t.layers.size(); ++i) {
        Layer& l = t.layers[i];
        const std::string name = fmt::format("layer {}", i);
        TESSERA_TRY(l.colour, vk::createImage(device, {extent, kLayerColourFormat, attachment},
                                              name + " colour"));
        TESSERA_TRY(l.depthOut, vk::createImage(device, {extent, kLayerDepthOutFormat, attachment},
                                                name + " novel depth"));
        TESSERA_TRY(l.depth, vk::createImage(device,
                                             {extent, pipelines.depthFormat,
                                              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                              VK_IMAGE_ASPECT_DEPTH_BIT},
                                             name + " depth"));
        const std::array views{l.colour.view.get(), l.depthOut.view.get(), l.depth.view.get()};
        TESSERA_TRY(l.framebuffer, vk::createFramebuffer(device, pipelines.clearPass.get(), views,
                                                         extent, name + " framebuffer"));
    }
    VkExtent2D e = {std::max(1u, (extent.width + 1) / 2), std::max(1u, (extent.height + 1) / 2)};
    for (int level = 0;; ++level) {
        TESSERA_TRY(auto image, vk::createImage(device,
                                                {e, kLevelFormat, VK_IMAGE_USAGE_STORAGE_BIT},
                                                fmt::format("fill level {}", level)));
        t.levels.push_back(std::move(image));
        if (e.width == 1 && e.height == 1) break;
        e = {std::max(1u, (e.width + 1) / 2), std::max(1u, (e.height + 1) / 2)};
    }
    TESSERA_TRY(t.output, vk::createImage(device,
                                          {extent, VK_FORMAT_R8G8B8A8_UNORM,
                                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                               VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                               VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
                                          "renderer output"));
    TESSERA_TRY(t.noViewDepth, vk::createImage(device,
                                               {{1, 1}, VK_FORMAT_R32_SFLOAT,
                                                VK_IMAGE_USAGE_STORAGE_BIT},
                                               "no view depth"));
    const std::array outputViews{t.output.view.get()};
    TESSERA_TRY(t.outputFramebuffer, vk::createFramebuffer(device, pipelines.outputPass.get(),
                                                           outputViews, extent, "output framebuffer"));

    const uint32_t tile = gpu::kFillTile;
    t.tileCount = ((extent.width + tile - 1) / tile) * ((extent.height + tile - 1) / tile);
    const VkDeviceSize tileBytes = (gpu::kHoleTilesHeaderWords + 2 * VkDeviceSize(t.tileCount)) * 4;
    TESSERA_TRY(t.holeTiles, vk::createBuffer(device, tileBytes,
                                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                  VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                                                  VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              vk::MemoryUsage::GpuOnly, "hole tiles"));
    const VkDescriptorBufferInfo tiles{t.holeTiles.get(), 0, VK_WHOLE_SIZE};

    const auto slots = uint32_t(uniforms.size());
    const auto levels = uint32_t(t.levels.size());
    const std::array sizes{
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, levels + 1},
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                             slots * 3 * gpu::kMaxLayers + 3 * (levels + 1)}};
    TESSERA_TRY(t.pool,
                vk::createDescriptorPool(device, slots + levels + 1, sizes, "frame targets"));
    // The blend's arrays have kMaxLayers slots; those past the layers in use alias layer 0
    // (valid descriptors, never read: the blend reads only the frame's layer count).
    std::array<VkDescriptorImageInfo, gpu::kMaxLayers> colours{}, depths{}, viewDepths{};
    for (size_t i = 0; i < colours.size(); ++i) {
        viewDepths[i] = {VK_NULL_HANDLE, t.noViewDepth.view.get(), VK_IMAGE_LAYOUT_GENERAL};
        const Layer& l = t.layers[i < t.layers.size() ? i : 0];
        colours[i] = {VK_NULL_HANDLE, l.colour.view.get(), VK_IMAGE_LAYOUT_GENERAL};
        depths[i] = {VK_NULL_HANDLE, l.depthOut.view.get(), VK_IMAGE_LAYOUT_GENERAL};
    }
    const VkDescriptorImageInfo out{VK_NULL_HANDLE, t.output.view.get(), VK_IMAGE_LAYOUT_GENERAL};
    for (uint32_t s = 0; s < slots; ++s) {
        TESSERA_TRY(auto set, vk::allocateDescriptorSet(device, t.pool.get(),
                                                        pipelines.blendSet.get()));
        const VkDescriptorBufferInfo ubo{uniforms[s].get(), 0, sizeof(gpu::FrameUniforms)};
        const std::array writes{
            vk::bufferWrite(set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &ubo),
            vk::imageWrite(set, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, colours.data(), gpu::kMaxLayers),
            vk::imageWrite(set, 2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, depths.data(), gpu::kMaxLayers),
            vk::imageWrite(set, 3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, viewDepths.data(), gpu::kMaxLayers)};
        vkUpdateDescriptorSets(device.handle(), uint32_t(writes.size()), writes.data(), 0, nullptr);
        t.blendSets.push_back(set);
    }
    // Sets 0 .. levels - 1: fine = level i, coarse = level i + 1; the last: coarse = level 0,
    // for pulling level 0 from the output and for filling the output's holes from it.
    for (uint32_t i = 0; i <= levels; ++i) {
        TESSERA_TRY(auto set, vk::allocateDescriptorSet(device, t.pool.get(),
                                                        pipelines.fillSet.get()));
        const uint32_t fineLevel = i < levels ? i : 0;
        const uint32_t coarseLevel = i < levels ? std::min(i + 1, levels - 1) : 0;
        const VkDescriptorImageInfo fine{VK_NULL_HANDLE, t.levels[fineLevel].view.get(),
                                         VK_IMAGE_LAYOUT_GENERAL};
        const VkDescriptorImageInfo coarse{VK_NULL_HANDLE, t.levels[coarseLevel].view.get(),
                                           VK_IMAGE_LAYOUT_GENERAL};
        const std::array writes{vk::imageWrite(set, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &fine),
                                vk::imageWrite(set, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &coarse),
                                vk::imageWrite(set, 2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &out),
                                vk::bufferWrite(set, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &tiles)};
        vkUpdateDescriptorSets(device.handle(), uint32_t(writes.size()), writes.data(), 0, nullptr);
        if (i < levels)
            t.fillSets.push_back(set);
        else
            t.outputFillSet = set;
    }
    return t;
}

}  // namespace tessera::renderer
