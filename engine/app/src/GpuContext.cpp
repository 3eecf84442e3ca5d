#include "GpuContext.h"

#include "ViewerOptions.h"
#include "tessera/core/Log.h"
#include "tessera/ibr/LayerCount.h"

namespace tessera::app {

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

void reportLayerCount(const ViewerOptions& o, const renderer::Renderer& renderer) {
    if (o.layers > 0) return;
    if (o.blendViews > renderer.viewsPerFrame())
        logInfo("--blend-views {}: this capture's frames draw {} layers, so all of them are blended", o.blendViews,
                renderer.viewsPerFrame());
    std::vector<ibr::ViewPose> poses;
    for (const renderer::ViewInfo& v : renderer.views()) poses.push_back(ibr::ViewPose::of(v.camera));
    const double turn = ibr::neighbourTurnDegrees(ibr::ViewIndex(poses));
    logInfo("{} layers a frame: neighbouring cameras turn {:.1f} degrees ({} than {:g}: --layers auto; "
            "--layers N to choose)",
            renderer.viewsPerFrame(), turn, turn > ibr::kTurningCaptureDegrees ? "more" : "less",
            ibr::kTurningCaptureDegrees);
}

Result<HeadlessGpu> HeadlessGpu::open(const ViewerOptions& o, const RendererFactory& factory) {
    GpuContextOptions options;
    options.deviceIndex = o.device;
    options.validation = o.validation;
    HeadlessGpu gpu;
    TESSERA_TRY(gpu.instance, createInstance(options));
    TESSERA_TRY(gpu.device, createDevice(gpu.instance, options, VK_NULL_HANDLE));
    renderer::RendererOptions rendererOptions;
    rendererOptions.gpuBudgetBytes = o.gpuBudgetMb << 20;
    rendererOptions.hostBudgetBytes = o.hostBudgetMb << 20;
    rendererOptions.viewsPerFrame = o.layers;
    rendererOptions.coverageWeight = o.coverageWeight;
    rendererOptions.warpSolve = o.warpSolve();
    TESSERA_TRY(gpu.renderer, factory(*gpu.device, o.package, rendererOptions));
    reportLayerCount(o, *gpu.renderer);
    return gpu;
}

Status HeadlessGpu::close() {
    if (device) TESSERA_CHECK(device->waitIdle());
    renderer.reset();
    device.reset();
    reportValidation(instance);
    return {};
}

}  // namespace tessera::app
