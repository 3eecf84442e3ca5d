#include "RendererPipelines.h"

#include <array>

#include <tessera/shaders/Shaders.h>

#include "FrameCore.h"
#include "SharedTypes.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Pipelines.h"
#include "tessera/vulkan/RenderPass.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::renderer {
namespace {

Result<vk::Owned<VkRenderPass>> createLayerPass(vk::Device& device, VkFormat depthFormat,
                                                bool clear, const char* name) {
    const VkAttachmentLoadOp load = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    // The blend reads the colour and novel-depth attachments as storage images: GENERAL.
    const VkImageLayout initialColour =
        clear ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_GENERAL;
    std::array<VkAttachmentDescription, 3> a{};
    const VkFormat formats[3] = {kLayerColourFormat, kLayerDepthOutFormat, depthFormat};
    for (size_t i = 0; i < 3; ++i) {
        a[i].format = formats[i];
        a[i].samples = VK_SAMPLE_COUNT_1_BIT;
        a[i].loadOp = load;
        a[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        a[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        a[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        a[i].initialLayout = initialColour;
        a[i].finalLayout = VK_IMAGE_LAYOUT_GENERAL;
    }
    a[2].initialLayout = clear ? VK_IMAGE_LAYOUT_UNDEFINED
                               : VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    a[2].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference colourRefs[2] = {{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                 {1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}};
    const VkAttachmentReference depthRef{2, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 2;
    subpass.pColorAttachments = colourRefs;
    subpass.pDepthStencilAttachment = &depthRef;

    const VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                  VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                  VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    const VkAccessFlags attachmentAccess =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    VkSubpassDependency deps[2]{};
    // Before: the previous pass on these attachments and the blend (a fragment shader) that
    // loaded them.
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = attachmentStages | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
    deps[0].srcAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    deps[0].dstStageMask = attachmentStages;
    deps[0].dstAccessMask = attachmentAccess;
    // After: the blend (a fragment shader) loads the layers, or the next layer pass does.
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = attachmentStages;
    deps[1].srcAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | attachmentStages;
    deps[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | attachmentAccess;
    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = 3;
    info.pAttachments = a.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = deps;
    VkRenderPass pass = VK_NULL_HANDLE;
    TESSERA_VK_CHECK(vkCreateRenderPass, device.handle(), &info, nullptr, &pass);
    return vk::Owned<VkRenderPass>(device, pass, name);
}

VkDescriptorSetLayoutBinding binding(uint32_t index, VkDescriptorType type, uint32_t count,
                                     VkShaderStageFlags stages) {
    return VkDescriptorSetLayoutBinding{index, type, count, stages, nullptr};
}

}  // namespace

Result<RendererPipelines> RendererPipelines::create(vk::Device& device) {
    // The fill_*.comp run 16x16 workgroups (on lavapipe fewer, larger workgroups cost less per
    // pixel); Vulkan only promises 128 invocations, every desktop GPU and lavapipe give 1024.
    constexpr uint32_t kWorkgroupInvocations = 16 * 16;
    const VkPhysicalDeviceLimits& limits = device.properties().limits;
    if (limits.maxComputeWorkGroupInvocations < kWorkgroupInvocations ||
        limits.maxComputeWorkGroupSize[0] < 16 || limits.maxComputeWorkGroupSize[1] < 16)
        return makeError("{}: compute workgroups of 16x16 invocations are not supported (at most "
                         "{}); the renderer needs them",
                         device.info().name, limits.maxComputeWorkGroupInvocations);
    RendererPipelines p;
    TESSERA_TRY(p.depthFormat, vk::chooseDepthFormat(device));
    TESSERA_TRY(p.clearPass, createLayerPass(device, p.depthFormat, true, "layer clear pass"));
    TESSERA_TRY(p.loadPass, createLayerPass(device, p.depthFormat, false, "layer load pass"));

    const VkShaderStageFlags graphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
    const std::array frameBindings{binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, graphics)};
    TESSERA_TRY(p.frameSet, vk::createDescriptorSetLayout(device, frameBindings, "frame set"));
    const std::array viewBindings{
        binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT),
        binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_FRAGMENT_BIT),
        binding(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT)};
    TESSERA_TRY(p.viewSet, vk::createDescriptorSetLayout(device, viewBindings, "view set"));
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    const std::array blendBindings{
        binding(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, fragment),
        binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gpu::kMaxLayers, fragment),
        binding(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gpu::kMaxLayers, fragment),
        binding(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, gpu::kMaxLayers, fragment)};
    TESSERA_TRY(p.blendSet, vk::createDescriptorSetLayout(device, blendBindings, "blend set"));
    const std::array fillBindings{binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, compute),
                                  binding(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, compute),
                                  binding(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, compute),
                                  binding(3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute)};
    TESSERA_TRY(p.fillSet, vk::createDescriptorSetLayout(device, fillBindings, "fill set"));
    std::array<VkDescriptorSetLayoutBinding, 9> warpBindings{};
    for (uint32_t b = 0; b < warpBindings.size(); ++b)
        warpBindings[b] = binding(b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute);
    TESSERA_TRY(p.warpSolveSet,
                vk::createDescriptorSetLayout(device, warpBindings, "warp solve set"));

    const std::array layerSets{p.frameSet.get(), p.viewSet.get()};
    const std::array layerPush{VkPushConstantRange{graphics, 0, sizeof(gpu::LayerPush)}};
    TESSERA_TRY(p.layerLayout,
                vk::createPipelineLayout(device, layerSets, layerPush, "layer pipeline layout"));
    const std::array blendSets{p.blendSet.get()};
    TESSERA_TRY(p.blendLayout, vk::createPipelineLayout(device, blendSets, {}, "blend layout"));
    const std::array fillSets{p.fillSet.get()};
    const std::array fillPush{VkPushConstantRange{compute, 0, sizeof(gpu::FillPush)}};
    TESSERA_TRY(p.fillLayout, vk::createPipelineLayout(device, fillSets, fillPush, "fill layout"));
    const std::array warpSets{p.warpSolveSet.get()};
    const std::array warpPush{VkPushConstantRange{compute, 0, sizeof(gpu::WarpSolvePush)}};
    TESSERA_TRY(p.warpSolveLayout,
                vk::createPipelineLayout(device, warpSets, warpPush, "warp solve layout"));
    TESSERA_TRY(p.warpSolve, vk::createComputePipeline(device, p.warpSolveLayout.get(),
                                                       shaders::warp_solve_comp,
                                                       "warp solve pipeline"));

    vk::GraphicsPipelineDesc desc;
    desc.layout = p.layerLayout.get();
    desc.renderPass = p.clearPass.get();
    desc.colourAttachments = 2;
    desc.depthTest = true;
    desc.depthWrite = true;
    desc.depthCompare = VK_COMPARE_OP_GREATER;  // reversed depth: near / z
    desc.vertexSpirv = shaders::planar_vert;
    desc.fragmentSpirv = shaders::planar_frag;
    TESSERA_TRY(p.planar, vk::createGraphicsPipeline(device, desc, "planar pipeline"));
    desc.vertexSpirv = shaders::warp_vert;
    desc.fragmentSpirv = shaders::warp_frag;
    desc.vertexBindings = {{0, sizeof(WarpVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertexAttributes = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(WarpVertex, novel))},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(WarpVertex, source))},
        {2, 0, VK_FORMAT_R32_SFLOAT, uint32_t(offsetof(WarpVertex, depth))},
        {3, 0, VK_FORMAT_R32_UINT, uint32_t(offsetof(WarpVertex, id))}};
    TESSERA_TRY(p.warp, vk::createGraphicsPipeline(device, desc, "warp pipeline"));
    // The blend: a full-screen triangle into the output, which fill_*.comp then read and write
    // as a storage image (GENERAL before and after).
    vk::RenderPassDesc outputDesc;
    outputDesc.colourLoad = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every pixel is written
    outputDesc.colourInitialLayout = VK_IMAGE_LAYOUT_GENERAL;
    outputDesc.colourFinalLayout = VK_IMAGE_LAYOUT_GENERAL;
    TESSERA_TRY(p.outputPass, vk::createRenderPass(device, outputDesc, "output pass"));
    vk::GraphicsPipelineDesc blendDesc;
    blendDesc.layout = p.blendLayout.get();
    blendDesc.renderPass = p.outputPass.get();
    blendDesc.vertexSpirv = shaders::fullscreen_position_vert;
    blendDesc.fragmentSpirv = shaders::blend_frag;
    TESSERA_TRY(p.blend, vk::createGraphicsPipeline(device, blendDesc, "blend pipeline"));
    blendDesc.fragmentSpirv = shaders::blend4_frag;
    TESSERA_TRY(p.blend4, vk::createGraphicsPipeline(device, blendDesc, "blend pipeline, 4 layers"));
    TESSERA_TRY(p.fillListTiles,
                vk::createComputePipeline(device, p.fillLayout.get(), shaders::fill_list_tiles_comp,
                                          "list hole tiles pipeline"));
    TESSERA_TRY(p.fillPull, vk::createComputePipeline(device, p.fillLayout.get(),
                                                      shaders::fill_pull_comp, "pull pipeline"));
    TESSERA_TRY(p.fillPullOutput,
                vk::createComputePipeline(device, p.fillLayout.get(), shaders::fill_pull_output_comp,
                                          "pull from output pipeline"));
    TESSERA_TRY(p.fillPush, vk::createComputePipeline(device, p.fillLayout.get(),
                                                      shaders::fill_push_comp, "push pipeline"));
    TESSERA_TRY(p.fillOutput,
                vk::createComputePipeline(device, p.fillLayout.get(), shaders::fill_output_comp,
                                          "fill output pipeline"));
    TESSERA_TRY(p.linearSampler, vk::createSampler(device, VK_FILTER_LINEAR,
                                                   VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 1.0f,
                                                   "linear sampler"));
    return p;
}

}  // namespace tessera::renderer
