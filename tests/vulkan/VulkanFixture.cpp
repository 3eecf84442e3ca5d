#include "VulkanFixture.h"

namespace tessera::vk::test {

std::string vulkanUnavailableReason() {
    InstanceOptions options;
    options.validation = Validation::Off;
    auto instance = Instance::create(options);
    if (!instance) return instance.error().message;
    auto devices = listPhysicalDevices(instance->handle(), VK_NULL_HANDLE);
    if (!devices) return devices.error().message;
    if (devices->empty()) return "no Vulkan device";
    return {};
}

Result<Instance> createValidatedInstance() {
    InstanceOptions options;
    options.appName = "tessera tests";
    options.validation = Validation::Require;
    options.synchronizationValidation = true;
    return Instance::create(options);
}

void VulkanFixture::SetUpTestSuite() {
    s_skipReason = vulkanUnavailableReason();
    if (!s_skipReason.empty()) return;
    auto instance = createValidatedInstance();
    if (!instance) {
        s_setupError = instance.error().message;
        return;
    }
    s_instance.emplace(std::move(instance).value());
    auto device = Device::create(*s_instance, {});
    if (!device) {
        s_setupError = device.error().message;
        return;
    }
    s_device = std::move(device).value();
}

void VulkanFixture::TearDownTestSuite() {
    s_device.reset();
    if (s_instance) expectNoValidationMessages(s_instance->validationLog());
    s_instance.reset();
}

void VulkanFixture::SetUp() {
    if (!s_skipReason.empty()) GTEST_SKIP() << "no Vulkan here: " << s_skipReason;
    ASSERT_TRUE(s_setupError.empty()) << s_setupError;
    s_instance->validationLog().clear();
}

void VulkanFixture::TearDown() {
    if (!s_device) return;
    // Destroys everything the test retired, so that bad destruction is reported here.
    auto idle = s_device->waitIdle();
    EXPECT_TRUE(idle.ok()) << (idle.ok() ? "" : idle.error().message);
    expectNoValidationMessages(s_instance->validationLog());
    s_instance->validationLog().clear();  // reported once, here
}

void VulkanFixture::expectNoValidationMessages(const ValidationLog& log) {
    EXPECT_EQ(log.errorCount(), 0u);
    EXPECT_EQ(log.warningCount(), 0u);
    for (const auto& message : log.messages()) ADD_FAILURE() << "validation: " << message;
}

}  // namespace tessera::vk::test
