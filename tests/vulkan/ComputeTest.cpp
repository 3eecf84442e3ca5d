// fill.comp writes a colour into a storage image; the readback holds exactly that colour.
#include <gtest/gtest.h>

#include <array>

#include <tessera/shaders/Shaders.h>

#include "VulkanFixture.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Pipelines.h"
#include "tessera/vulkan/Transfer.h"

namespace tessera::vk {
namespace {

class Compute : public test::VulkanFixture {};

TEST_F(Compute, FillShaderWritesExactColour) {
    // Odd sizes: the shader's bounds check and a partial last workgroup are exercised.
    const VkExtent2D extent{37, 23};
    ImageDesc desc;
    desc.extent = extent;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    auto image = createImage(device(), desc, "fill target");
    ASSERT_TRUE(image.ok()) << image.error().message;

    VkDescriptorSetLayoutBinding binding{};
    binding.binding = 0;
    binding.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    auto setLayout = createDescriptorSetLayout(device(), {&binding, 1}, "fill set layout");
    ASSERT_TRUE(setLayout.ok());
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, 16};
    const VkDescriptorSetLayout layouts[] = {setLayout->get()};
    auto layout = createPipelineLayout(device(), layouts, {&push, 1}, "fill layout");
    ASSERT_TRUE(layout.ok());
    auto pipeline = createComputePipeline(device(), layout->get(), shaders::fill_comp, "fill");
    ASSERT_TRUE(pipeline.ok()) << pipeline.error().message;

    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1};
    auto pool = createDescriptorPool(device(), 1, {&size, 1}, "fill pool");
    ASSERT_TRUE(pool.ok());
    auto set = allocateDescriptorSet(device(), pool->get(), setLayout->get());
    ASSERT_TRUE(set.ok());
    VkDescriptorImageInfo imageInfo{VK_NULL_HANDLE, image->view.get(), VK_IMAGE_LAYOUT_GENERAL};
    VkWriteDescriptorSet write{};
    write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    write.dstSet = *set;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    write.pImageInfo = &imageInfo;
    vkUpdateDescriptorSets(device().handle(), 1, &write, 0, nullptr);

    // Exactly representable in UNORM8: 0.2 * 255 = 51, 0.4 * 255 = 102, 0.6 * 255 = 153.
    const std::array<float, 4> colour{0.2f, 0.4f, 0.6f, 1.0f};
    const std::array<uint8_t, 4> expected{51, 102, 153, 255};
    auto submitted = submitOnce(device(), [&](VkCommandBuffer cmd) -> Status {
        transitionImage(cmd, image->get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_GENERAL);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline->get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout->get(), 0, 1, &*set, 0,
                                nullptr);
        vkCmdPushConstants(cmd, layout->get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, 16, colour.data());
        vkCmdDispatch(cmd, (extent.width + 15) / 16, (extent.height + 15) / 16, 1);
        return {};
    });
    ASSERT_TRUE(submitted.ok()) << submitted.error().message;

    auto pixels = readbackImage(device(), *image, VK_IMAGE_LAYOUT_GENERAL);
    ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    ASSERT_EQ(pixels->size(), size_t(extent.width) * extent.height * 4);
    size_t wrong = 0;
    for (size_t i = 0; i < pixels->size(); i += 4)
        for (size_t c = 0; c < 4; ++c) wrong += (*pixels)[i + c] != expected[c];
    EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace tessera::vk
