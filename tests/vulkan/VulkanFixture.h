#pragma once
// The fixture of the Vulkan tests: one validated instance and device per test suite
// (lavapipe in CI), synchronisation validation on; a test fails when the validation layers
// reported any error or warning while it ran. Without any Vulkan device the tests skip.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Instance.h"

namespace tessera::vk::test {

// Why Vulkan tests cannot run here (no loader, no driver, no device); empty when they can.
std::string vulkanUnavailableReason();

// A validated instance (Validation::Require: missing layers fail the test, not skip it).
Result<Instance> createValidatedInstance();

class VulkanFixture : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;
    void TearDown() override;

    Device& device() { return *s_device; }
    Instance& instance() { return *s_instance; }

    // Fails the current test when the validation log is not empty.
    static void expectNoValidationMessages(const ValidationLog& log);

private:
    static inline std::optional<Instance> s_instance;
    static inline std::unique_ptr<Device> s_device;
    static inline std::string s_skipReason;
    static inline std::string s_setupError;
};

}  // namespace tessera::vk::test
