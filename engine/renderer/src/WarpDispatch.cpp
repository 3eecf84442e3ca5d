#include "WarpDispatch.h"

#include <algorithm>

#include "tessera/ibr/WarpPlausibility.h"
#include "tessera/vulkan/Barriers.h"

namespace tessera::renderer {

void warpSolveBarrierBefore(VkCommandBuffer cmd) {
    vk::memoryBarrier(cmd,
                      {VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_ACCESS_SHADER_WRITE_BIT},
                      {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT});
}

void warpSolveBarrierAfter(VkCommandBuffer cmd) {
    vk::memoryBarrier(cmd, {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT},
                      {VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT});
}

void recordWarpSolve(VkCommandBuffer cmd, const RendererPipelines& p, const GpuView& gpu,
                     const ViewData& view, const ModeBatches& batches, const ibr::Camera& novel) {
    if (batches.warpDrawCount == 0) return;
    // The novel camera relative to the view's centre, in double before the floats: the
    // records hold points relative to it, so the device projects small numbers.
    const Eigen::Matrix3d& r = novel.rotation();
    const Eigen::Vector3d t = r * view.camera.centre() + novel.translation();
    gpu::WarpSolvePush push{};
    gpu::vec4* rows[3] = {&push.row0, &push.row1, &push.row2};
    for (int i = 0; i < 3; ++i)
        *rows[i] = {float(r(i, 0)), float(r(i, 1)), float(r(i, 2)), float(t(i))};
    const auto& k = novel.intrinsics();
    push.intrinsics = {float(k.fx), float(k.fy), float(k.cx), float(k.cy)};
    push.bound = {float(ibr::WarpPlausibilityOptions{}.maxTriangleAreaRatio), 0, 0, 0};
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.warpSolve.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.warpSolveLayout.get(), 0, 1,
                            &gpu.warpSet, 0, nullptr);
    // An invocation per superpixel; Vulkan promises 65535 workgroups per dimension.
    const uint32_t perDispatch = 65535u * uint32_t(gpu::kWarpSolveGroup);
    for (uint32_t done = 0; done < batches.warpDrawCount; done += perDispatch) {
        const uint32_t count = std::min(perDispatch, batches.warpDrawCount - done);
        push.draws = {batches.warpDrawFirst + done, count, 0, 0};
        vkCmdPushConstants(cmd, p.warpSolveLayout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                           sizeof(push), &push);
        vkCmdDispatch(cmd, (count + gpu::kWarpSolveGroup - 1) / gpu::kWarpSolveGroup, 1, 1);
    }
}

}  // namespace tessera::renderer
