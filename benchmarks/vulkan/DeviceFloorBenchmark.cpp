// The floor of a frame on this device: the cost of the simplest passes a frame of the
// renderer is made of, at the renderer's size.
//   compute: a compute pass that stores one constant per pixel (fill.comp, 16x16 groups: on
//            lavapipe faster than 8x8 ones and no slower than 32x32) —
//            what the blend and the hole filling can cost at the very least, each;
//   layers:  4 render passes that clear colour + depth and draw one full-screen triangle
//            writing its interpolated texture coordinate (fullscreen_uv.frag) — what
//            drawing 4 layers can cost at the very least, before any texturing or masking.
// Each figure is the median over --repeats of one submission of --batch passes (divided by
// the batch), so the submission's own cost hardly counts. Prints milliseconds, and the floor
// of a frame: the 4 layers and the blend (one more full-screen draw), before any texturing,
// masking, weighting or hole filling.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <vector>

#include <tessera/shaders/Shaders.h>

#include "tessera/core/Log.h"
#include "tessera/shell/GpuContext.h"
#include "tessera/vulkan/Barriers.h"
#include "tessera/vulkan/Commands.h"
#include "tessera/vulkan/Device.h"
#include "tessera/vulkan/Memory.h"
#include "tessera/vulkan/OffscreenTarget.h"
#include "tessera/vulkan/Pipelines.h"

using namespace tessera;

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// Median milliseconds per pass of `record` (which records `batch` passes).
Result<double> time(vk::Device& device, int repeats, int batch,
                    const std::function<void(VkCommandBuffer)>& record) {
    std::vector<double> ms;
    for (int r = 0; r <= repeats; ++r) {  // the first one warms up
        const auto start = Clock::now();
        TESSERA_CHECK(vk::submitOnce(device, [&](VkCommandBuffer cmd) -> Status {
            record(cmd);
            return {};
        }));
        if (r > 0) ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() / batch);
    }
    return median(ms);
}

Result<double> computeFloor(vk::Device& device, VkExtent2D extent, int repeats, int batch) {
    vk::ImageDesc desc;
    desc.extent = extent;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
    TESSERA_TRY(auto image, vk::createImage(device, desc, "floor image"));
    VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1,
                                         VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    TESSERA_TRY(auto setLayout, vk::createDescriptorSetLayout(device, {&binding, 1}, "floor set"));
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, 16};
    const VkDescriptorSetLayout layouts[] = {setLayout.get()};
    TESSERA_TRY(auto layout, vk::createPipelineLayout(device, layouts, {&push, 1}, "floor layout"));
    TESSERA_TRY(auto pipeline, vk::createComputePipeline(device, layout.get(), shaders::fill_comp, "fill"));
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1};
    TESSERA_TRY(auto pool, vk::createDescriptorPool(device, 1, {&size, 1}, "floor pool"));
    TESSERA_TRY(auto set, vk::allocateDescriptorSet(device, pool.get(), setLayout.get()));
    const VkDescriptorImageInfo info{VK_NULL_HANDLE, image.view.get(), VK_IMAGE_LAYOUT_GENERAL};
    const VkWriteDescriptorSet write = vk::imageWrite(set, 0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, &info);
    vkUpdateDescriptorSets(device.handle(), 1, &write, 0, nullptr);
    const std::array<float, 4> colour{0.2f, 0.4f, 0.6f, 1.0f};
    return time(device, repeats, batch, [&](VkCommandBuffer cmd) {
        vk::transitionImage(cmd, image.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                            VK_IMAGE_LAYOUT_GENERAL);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.get(), 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(colour), colour.data());
        for (int i = 0; i < batch; ++i) {
            vkCmdDispatch(cmd, (extent.width + 15) / 16, (extent.height + 15) / 16, 1);
            vk::memoryBarrier(cmd, {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT},
                              {VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT});
        }
    });
}

Result<double> layersFloor(vk::Device& device, VkExtent2D extent, int repeats, int batch) {
    vk::OffscreenTargetDesc desc;
    desc.extent = extent;
    std::vector<vk::OffscreenTarget> layers;
    for (int i = 0; i < 4; ++i) {
        TESSERA_TRY(auto target, vk::OffscreenTarget::create(device, desc, "floor layer"));
        layers.push_back(std::move(target));
    }
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 8};
    TESSERA_TRY(auto layout, vk::createPipelineLayout(device, {}, {&push, 1}, "floor layout"));
    vk::GraphicsPipelineDesc p;
    p.vertexSpirv = shaders::fullscreen_vert;
    p.fragmentSpirv = shaders::fullscreen_uv_frag;
    p.layout = layout.get();
    p.renderPass = layers[0].renderPass();
    p.depthTest = true;
    p.depthWrite = true;
    TESSERA_TRY(auto pipeline, vk::createGraphicsPipeline(device, p, "floor layers"));
    const float blueAlpha[2] = {0.2f, 1.0f};
    return time(device, repeats, batch, [&](VkCommandBuffer cmd) {
        for (int i = 0; i < batch; ++i)
            for (const auto& layer : layers) {
                layer.begin(cmd, {0.0f, 0.0f, 0.0f, 0.0f});
                vk::setViewportAndScissor(cmd, extent);
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
                vkCmdPushConstants(cmd, layout.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, 8, blueAlpha);
                vkCmdDraw(cmd, 3, 1, 0, 0);
                layer.end(cmd);
            }
    });
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"bench_device_floor: the cost of the simplest full-screen passes on this device"};
    std::string size = "1280x720";
    int repeats = 15, batch = 4;
    cli.add_option("--size", size, "Pass size WxH")->capture_default_str();
    cli.add_option("--repeats", repeats, "Timed submissions per figure (median)")->capture_default_str()
        ->check(CLI::Range(1, 10000));
    cli.add_option("--batch", batch, "Passes per submission")->capture_default_str()->check(CLI::Range(1, 1000));
    CLI11_PARSE(cli, argc, argv);
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0) {
        logError("--size {}: expected WxH, e.g. 1280x720", size);
        return 2;
    }
    const VkExtent2D extent{uint32_t(w), uint32_t(h)};
    shell::GpuContextOptions options;
    auto instance = shell::createInstance(options);
    if (!instance) {
        logError("{}", instance.error().message);
        return 1;
    }
    auto device = shell::createDevice(*instance, options, VK_NULL_HANDLE);
    if (!device) {
        logError("{}", device.error().message);
        return 1;
    }
    auto compute = computeFloor(**device, extent, repeats, batch);
    auto layers = layersFloor(**device, extent, repeats, batch);
    if (!compute || !layers) {
        logError("{}", (!compute ? compute.error() : layers.error()).message);
        return 1;
    }
    std::printf("device floor at %dx%d on %s (median of %d, %d passes per submission)\n", w, h,
                (*device)->info().name.c_str(), repeats, batch);
    std::printf("  compute pass, one store per pixel:          %8.2f ms\n", *compute);
    std::printf("  4 layers, clear + one full-screen triangle: %8.2f ms\n", *layers);
    // The renderer's blend is one more full-screen draw into the output: a fifth such pass.
    const double frame = *layers * 5.0 / 4.0;
    std::printf("  a frame of 4 layers + a full-screen blend:  %8.2f ms (at most %.1f FPS)\n", frame,
                1000.0 / frame);
    return 0;
}
