// Instance and device creation, device selection, debug names and error paths.
#include <gtest/gtest.h>

#include "VulkanFixture.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/Pipelines.h"

namespace tessera::vk {
namespace {

PhysicalDeviceInfo fakeDevice(uint32_t index, VkPhysicalDeviceType type, std::string name) {
    PhysicalDeviceInfo info;
    info.index = index;
    info.type = type;
    info.name = std::move(name);
    info.apiVersion = VK_API_VERSION_1_3;
    info.queueFamily = 0;
    return info;
}

TEST(DeviceSelection, PrefersDiscreteThenIntegratedThenCpu) {
    std::vector<PhysicalDeviceInfo> devices{
        fakeDevice(0, VK_PHYSICAL_DEVICE_TYPE_CPU, "llvmpipe"),
        fakeDevice(1, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, "igpu"),
        fakeDevice(2, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, "dgpu"),
    };
    auto chosen = selectPhysicalDevice(devices, std::nullopt);
    ASSERT_TRUE(chosen.ok());
    EXPECT_EQ(chosen->name, "dgpu");
    devices.pop_back();
    chosen = selectPhysicalDevice(devices, std::nullopt);
    ASSERT_TRUE(chosen.ok());
    EXPECT_EQ(chosen->name, "igpu");
    devices.pop_back();
    chosen = selectPhysicalDevice(devices, std::nullopt);
    ASSERT_TRUE(chosen.ok());
    EXPECT_EQ(chosen->name, "llvmpipe");
}

TEST(DeviceSelection, SkipsUnsuitableAndHonoursIndex) {
    std::vector<PhysicalDeviceInfo> devices{
        fakeDevice(0, VK_PHYSICAL_DEVICE_TYPE_CPU, "llvmpipe"),
        fakeDevice(1, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, "old"),
    };
    devices[1].apiVersion = VK_API_VERSION_1_1;
    devices[1].unsuitable = "supports Vulkan 1.1 only, 1.2 is needed";
    auto chosen = selectPhysicalDevice(devices, std::nullopt);
    ASSERT_TRUE(chosen.ok());
    EXPECT_EQ(chosen->name, "llvmpipe");

    chosen = selectPhysicalDevice(devices, 0u);
    ASSERT_TRUE(chosen.ok());
    EXPECT_EQ(chosen->index, 0u);

    auto unsuitable = selectPhysicalDevice(devices, 1u);
    ASSERT_FALSE(unsuitable.ok());
    EXPECT_NE(unsuitable.error().message.find("1.2 is needed"), std::string::npos);

    auto missing = selectPhysicalDevice(devices, 7u);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("device 7 does not exist"), std::string::npos);
    EXPECT_NE(missing.error().message.find("llvmpipe"), std::string::npos);

    auto none = selectPhysicalDevice({}, std::nullopt);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("no Vulkan device"), std::string::npos);
}

TEST(Device, CreatesNamesAndDestroysCleanly) {
    const std::string reason = test::vulkanUnavailableReason();
    if (!reason.empty()) GTEST_SKIP() << "no Vulkan here: " << reason;
    auto instance = test::createValidatedInstance();
    ASSERT_TRUE(instance.ok()) << instance.error().message;
    EXPECT_TRUE(instance->validationEnabled());
    ASSERT_TRUE(instance->debugUtilsEnabled());
    {
        auto devices = listPhysicalDevices(instance->handle(), VK_NULL_HANDLE);
        ASSERT_TRUE(devices.ok());
        ASSERT_FALSE(devices->empty());
        const std::string listing = describeDevices(*devices);

        auto device = Device::create(*instance, {});
        ASSERT_TRUE(device.ok()) << device.error().message;
        Device& d = **device;
        EXPECT_FALSE(d.info().name.empty());
        EXPECT_NE(listing.find(d.info().name), std::string::npos);
        EXPECT_GE(d.properties().apiVersion, VK_API_VERSION_1_2);
        EXPECT_NE(d.queue(), VK_NULL_HANDLE);

        // The explicit index of the chosen device selects the same device.
        DeviceOptions byIndex;
        byIndex.deviceIndex = d.info().index;
        auto again = Device::create(*instance, byIndex);
        ASSERT_TRUE(again.ok()) << again.error().message;
        EXPECT_EQ((*again)->physical(), d.physical());

        DeviceOptions outOfRange;
        outOfRange.deviceIndex = static_cast<uint32_t>(devices->size());
        auto bad = Device::create(*instance, outOfRange);
        ASSERT_FALSE(bad.ok());
        EXPECT_NE(bad.error().message.find("does not exist"), std::string::npos);

        // Named objects; memory counted while alive and after deferred destruction.
        const uint64_t before = d.memoryStats().bytesInUse;
        {
            auto buffer = createBuffer(d, 4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       MemoryUsage::GpuOnly, "named test buffer");
            ASSERT_TRUE(buffer.ok()) << buffer.error().message;
            EXPECT_GE(d.memoryStats().bytesInUse, before + 4096);
            d.setName(VK_OBJECT_TYPE_BUFFER, handleBits(buffer->get()), "renamed test buffer");
        }
        EXPECT_GT(d.deletionQueue().pending(), 0u);  // retired, not yet destroyed
        ASSERT_TRUE(d.waitIdle().ok());
        EXPECT_EQ(d.deletionQueue().pending(), 0u);
        EXPECT_EQ(d.memoryStats().bytesInUse, before);
    }
    EXPECT_EQ(instance->validationLog().errorCount(), 0u);
    EXPECT_EQ(instance->validationLog().warningCount(), 0u);
    for (const auto& message : instance->validationLog().messages())
        ADD_FAILURE() << "validation: " << message;
}

class DeviceErrors : public test::VulkanFixture {};

TEST_F(DeviceErrors, RejectsBadRequestsWithClearErrorsAndMakesSamplers) {
    auto empty = createBuffer(device(), 0, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::GpuOnly,
                              "empty buffer");
    ASSERT_FALSE(empty.ok());
    EXPECT_NE(empty.error().message.find("empty buffer"), std::string::npos);

    ImageDesc huge;
    huge.extent = {device().properties().limits.maxImageDimension2D + 1, 4};
    huge.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    auto image = createImage(device(), huge, "huge image");
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find("exceeds"), std::string::npos);

    auto sampler = createSampler(device(), VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                 16.0f, "linear clamp sampler");
    EXPECT_TRUE(sampler.ok()) << sampler.error().message;

    const uint32_t garbage[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    auto module = createShaderModule(device(), garbage, "garbage shader");
    ASSERT_FALSE(module.ok());
    EXPECT_NE(module.error().message.find("not SPIR-V"), std::string::npos);
}

}  // namespace
}  // namespace tessera::vk

namespace tessera::vk {
namespace {

TEST_F(DeviceErrors, MemoryBudgetRefusesAllocationsOverIt) {
    const uint64_t inUse = device().memoryStats().bytesInUse;
    device().setMemoryBudget(inUse + (1u << 20));
    auto fits = createBuffer(device(), 512u << 10, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUsage::GpuOnly, "fits the budget");
    ASSERT_TRUE(fits.ok()) << fits.error().message;
    auto over = createBuffer(device(), 768u << 10, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUsage::GpuOnly, "over the budget");
    ASSERT_FALSE(over.ok());
    EXPECT_NE(over.error().message.find("GPU memory budget"), std::string::npos);
    EXPECT_NE(over.error().message.find("over the budget"), std::string::npos);
    // The refused allocation left no trace in the statistics.
    EXPECT_EQ(device().memoryStats().bytesInUse, inUse + fits->allocation.size);
    // Freed (after the deferred deletion) memory makes room again.
    fits = Error{"dropped"};
    ASSERT_TRUE(device().waitIdle().ok());
    auto now = createBuffer(device(), 768u << 10, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            MemoryUsage::GpuOnly, "fits after eviction");
    EXPECT_TRUE(now.ok());
    device().setMemoryBudget(0);
}

class ValidationLayers : public test::VulkanFixture {};

// The messenger catches a deliberate misuse, and the message names the object by its
// debug name (so names reach the layers). The log is cleared: the misuse is intended.
TEST_F(ValidationLayers, ReportsMisuseNamingTheObject) {
    ImageDesc desc;
    desc.extent = {8, 8};
    desc.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // no usage that allows a view
    auto image = createImage(device(), desc, "deliberately viewless image");
    ASSERT_TRUE(image.ok());
    EXPECT_FALSE(image->view);
    ASSERT_EQ(instance().validationLog().errorCount(), 0u);

    VkImageViewCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    info.image = image->get();
    info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    info.format = desc.format;
    info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    if (vkCreateImageView(device().handle(), &info, nullptr, &view) == VK_SUCCESS)
        Owned<VkImageView> owner(device(), view, "invalid view");
    EXPECT_GE(instance().validationLog().errorCount(), 1u);
    bool named = false;
    for (const auto& message : instance().validationLog().messages())
        named |= message.find("deliberately viewless image") != std::string::npos;
    EXPECT_TRUE(named);
    instance().validationLog().clear();
}

}  // namespace
}  // namespace tessera::vk
