#include "ViewerGpu.h"

#include "ViewerOptions.h"
#include "tessera/core/Log.h"
#include "tessera/ibr/LayerCount.h"
#include "tessera/shell/GpuContext.h"

namespace tessera::app {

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

renderer::RendererOptions rendererOptions(const ViewerOptions& o) {
    renderer::RendererOptions options;
    options.gpuBudgetBytes = o.gpuBudgetMb << 20;
    options.hostBudgetBytes = o.hostBudgetMb << 20;
    options.viewsPerFrame = o.layers;
    options.coverageWeight = o.coverageWeight;
    options.warpSolve = o.warpSolve();
    return options;
}

Result<HeadlessGpu> HeadlessGpu::open(const ViewerOptions& o, const RendererFactory& factory) {
    const shell::GpuContextOptions options = o.shared.gpuContextOptions();
    HeadlessGpu gpu;
    TESSERA_TRY(gpu.instance, shell::createInstance(options));
    TESSERA_TRY(gpu.device, shell::createDevice(gpu.instance, options, VK_NULL_HANDLE));
    TESSERA_TRY(gpu.renderer, factory(*gpu.device, o.package, rendererOptions(o)));
    reportLayerCount(o, *gpu.renderer);
    return gpu;
}

Status HeadlessGpu::close() {
    if (device) TESSERA_CHECK(device->waitIdle());
    renderer.reset();
    device.reset();
    shell::reportValidation(instance);
    return {};
}

}  // namespace tessera::app
