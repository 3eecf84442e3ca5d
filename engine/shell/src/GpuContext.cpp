#include "tessera/shell/GpuContext.h"

#include "tessera/core/Log.h"

namespace tessera::shell {

Result<vk::Instance> createInstance(const GpuContextOptions& options) {
    vk::InstanceOptions instanceOptions;
    instanceOptions.appName = "tessera-view";
    instanceOptions.validation = options.validation ? vk::Validation::Require : vk::Validation::Auto;
    instanceOptions.synchronizationValidation = options.validation;
    instanceOptions.extensions = options.instanceExtensions;
    auto instance = vk::Instance::create(instanceOptions);
    if (!instance)
        return makeError("vulkan: cannot start Vulkan: {} (install the packages scripts/setup installs)",
                         instance.error().message);
    return instance;
}

void reportValidation(const vk::Instance& instance) {
    if (!instance.validationEnabled()) return;
    const vk::ValidationLog& log = instance.validationLog();
    for (const std::string& message : log.messages()) logInfo("validation: {}", message);
    logInfo("validation: {} errors, {} warnings", log.errorCount(), log.warningCount());
}

Result<std::unique_ptr<vk::Device>> createDevice(const vk::Instance& instance,
                                                 const GpuContextOptions& options,
                                                 VkSurfaceKHR surface) {
    vk::DeviceOptions deviceOptions;
    deviceOptions.deviceIndex = options.deviceIndex;
    deviceOptions.surface = surface;
    auto created = vk::Device::create(instance, deviceOptions);
    if (!created) return created.error().withContext("vulkan");
    auto device = std::move(created).value();
    logVerbose("Vulkan device: {}", device->info().name);
    return device;
}

}  // namespace tessera::shell
