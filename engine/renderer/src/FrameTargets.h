#pragma once
// The per-size GPU targets of a frame, reused frame to frame and recreated when the output
// size changes: one layer per view drawn (colour, novel depth, depth buffer + framebuffer;
// RendererOptions::viewsPerFrame of them, at most kMaxLayers), the pull-push
// level chain, the output image, the list of its tiles with holes, and the descriptor sets of the blend (one per frame slot,
// each with its own uniform buffer) and of the fill (one per level).

#include <array>
#include <vector>

#include "RendererPipelines.h"
#include "SharedTypes.h"
#include "tessera/vulkan/Memory.h"

namespace tessera::renderer {

struct Layer {
    vk::Image colour, depthOut, depth;
    vk::Owned<VkFramebuffer> framebuffer;
};

struct FrameTargets {
    VkExtent2D extent{};
    std::vector<Layer> layers;
    std::vector<vk::Image> levels;  // pull-push levels: 0 at half size, each next one half
    vk::Image output;
    vk::Image noViewDepth;  // 1x1, the blend's view depth images past the frame's views
    vk::Owned<VkFramebuffer> outputFramebuffer;  // the blend draws into the output
    vk::Buffer holeTiles;  // the output's tiles with a hole (SharedTypes.h kFillTile)
    uint32_t tileCount = 0;
    bool initialised = false;  // levels and output moved out of UNDEFINED
    vk::Owned<VkDescriptorPool> pool;
    std::vector<VkDescriptorSet> blendSets;  // per frame slot
    std::vector<VkDescriptorSet> fillSets;   // per level: fine = level i, coarse = i + 1
    VkDescriptorSet outputFillSet = VK_NULL_HANDLE;  // coarse = level 0, the output

    static Result<FrameTargets> create(vk::Device& device, VkExtent2D extent, int layerCount,
                                       const RendererPipelines& pipelines,
                                       const std::vector<vk::Buffer>& uniforms);
};

}  // namespace tessera::renderer
