#pragma once
// Shader modules, layouts and pipelines from embedded SPIR-V words
// (tessera::shaders::foo_comp from <tessera/shaders/Shaders.h>).

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "tessera/core/Result.h"
#include "tessera/vulkan/Owned.h"

namespace tessera::vk {

class Device;

Result<Owned<VkShaderModule>> createShaderModule(Device& device, std::span<const uint32_t> spirv,
                                                 std::string_view name);

Result<Owned<VkDescriptorSetLayout>> createDescriptorSetLayout(
    Device& device, std::span<const VkDescriptorSetLayoutBinding> bindings, std::string_view name);

Result<Owned<VkPipelineLayout>> createPipelineLayout(
    Device& device, std::span<const VkDescriptorSetLayout> setLayouts,
    std::span<const VkPushConstantRange> pushConstants, std::string_view name);

Result<Owned<VkDescriptorPool>> createDescriptorPool(Device& device, uint32_t maxSets,
                                                     std::span<const VkDescriptorPoolSize> sizes,
                                                     std::string_view name);
// Sets are freed with their pool (no per-set free).
Result<VkDescriptorSet> allocateDescriptorSet(Device& device, VkDescriptorPool pool,
                                              VkDescriptorSetLayout layout);

// One vkUpdateDescriptorSets entry: `count` images (or one buffer) at `binding` of `set`.
// The infos must outlive the update call.
VkWriteDescriptorSet imageWrite(VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                                const VkDescriptorImageInfo* infos, uint32_t count = 1);
VkWriteDescriptorSet bufferWrite(VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                                 const VkDescriptorBufferInfo* info);

Result<Owned<VkPipeline>> createComputePipeline(Device& device, VkPipelineLayout layout,
                                                std::span<const uint32_t> spirv,
                                                std::string_view name);

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertexSpirv;
    std::span<const uint32_t> fragmentSpirv;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    uint32_t subpass = 0;
    uint32_t colourAttachments = 1;
    std::vector<VkVertexInputBindingDescription> vertexBindings;
    std::vector<VkVertexInputAttributeDescription> vertexAttributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    bool blend = false;  // premultiplied-alpha "over" when on
};

// Viewport and scissor are dynamic state: set them when recording.
Result<Owned<VkPipeline>> createGraphicsPipeline(Device& device, const GraphicsPipelineDesc& desc,
                                                 std::string_view name);

}  // namespace tessera::vk
