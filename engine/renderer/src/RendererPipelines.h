#pragma once
// The renderer's fixed GPU objects: the layer render passes (clear and load variants, the
// same attachments), descriptor set layouts, pipeline layouts, pipelines and samplers.

#include <vulkan/vulkan.h>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {
class Device;
}

namespace tessera::renderer {

// Layer attachments: 0 colour RGBA8 (rgb, label code), 1 depth R32F (novel z), 2 depth.
inline constexpr VkFormat kLayerColourFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kLayerDepthOutFormat = VK_FORMAT_R32_SFLOAT;
inline constexpr VkFormat kLevelFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

struct RendererPipelines {
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    vk::Owned<VkRenderPass> clearPass;  // planar batches: clears, ends GENERAL (blend loads)
    vk::Owned<VkRenderPass> loadPass;   // warp batches: keeps what the planar pass drew
    vk::Owned<VkRenderPass> outputPass; // the blend: the output, GENERAL before and after
    vk::Owned<VkDescriptorSetLayout> frameSet;  // 0: FrameUniforms
    vk::Owned<VkDescriptorSetLayout> viewSet;   // 0 image (sampled), 1 labels (storage), 2 quads
    vk::Owned<VkDescriptorSetLayout> blendSet;  // 0 frame, 1 colours, 2 depths
    vk::Owned<VkDescriptorSetLayout> fillSet;   // 0 fine, 1 coarse, 2 output, 3 hole tiles
    vk::Owned<VkDescriptorSetLayout> warpSolveSet;  // warp_solve.comp's 9 storage buffers
    vk::Owned<VkPipelineLayout> layerLayout, blendLayout, fillLayout, warpSolveLayout;
    vk::Owned<VkPipeline> warpSolve;  // the SWARP solve on the device
    // blend4: the blend compiled for frames of at most 4 layers (blend4.frag), blend for 8.
    vk::Owned<VkPipeline> planar, warp, blend, blend4;
    vk::Owned<VkPipeline> fillListTiles, fillPull, fillPullOutput, fillPush, fillOutput;  // pull-push steps
    vk::Owned<VkSampler> linearSampler;  // the views' images

    static Result<RendererPipelines> create(vk::Device& device);
};

}  // namespace tessera::renderer
