// The SWARP solve on the device (shaders/warp_solve.comp) against the CPU reference
// (engine/frame/src/WarpSolve.cpp): the same frames rendered both ways agree within 1/255
// per channel (but for the rare pixel on a triangle edge, below), and every warped vertex
// within 1e-3 px, the plausibility fallback included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "RendererTestCapture.h"
#include "tessera/renderer/Renderer.h"
#include "vulkan/VulkanFixture.h"

using namespace tessera;
using renderer::RenderMode;

namespace {

class WarpOnDeviceTest : public vk::test::VulkanFixture {};

TEST_F(WarpOnDeviceTest, MatchesTheCpuReference) {
    ASSERT_TRUE(rendererCapture().error.empty()) << rendererCapture().error;
    renderer::RendererOptions options;
    options.warpSolve = renderer::WarpSolve::Device;  // frames may then solve either way
    auto opened = renderer::Renderer::open(device(), rendererCapture().package, options);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    renderer::Renderer& r = **opened;
    ASSERT_FALSE(r.testCameras().empty());
    size_t vertices = 0;
    for (const auto& test : r.testCameras())
        for (RenderMode mode : {RenderMode::SWarp, RenderMode::Selective}) {
            std::array<std::vector<uint8_t>, 2> pixels;
            std::array<std::array<std::vector<std::array<float, 2>>, 4>, 2> warped;
            for (int onDevice = 0; onDevice < 2; ++onDevice) {
                renderer::RenderSettings settings{mode};
                settings.warpSolve = onDevice == 1 ? renderer::WarpSolve::Device : renderer::WarpSolve::Cpu;
                auto out = r.renderToPixels(test.camera, settings);
                ASSERT_TRUE(out.ok()) << out.error().message;
                pixels[size_t(onDevice)] = std::move(*out);
                for (int layer = 0; layer < 4; ++layer) {
                    auto v = r.lastWarpVertices(layer);
                    ASSERT_TRUE(v.ok()) << v.error().message;
                    warped[size_t(onDevice)][size_t(layer)] = std::move(*v);
                }
            }
            const std::string what = std::string(renderer::modeName(mode)) + " at " + test.name;
            ASSERT_EQ(pixels[0].size(), pixels[1].size()) << what;
            int worstPixel = 0;
            size_t over = 0;
            for (size_t i = 0; i < pixels[0].size(); ++i) {
                const int d = std::abs(int(pixels[0][i]) - int(pixels[1][i]));
                worstPixel = std::max(worstPixel, d);
                over += d > 1 ? 1 : 0;
            }
            // Within 1/255 but where a pixel centre lies within the vertices' float error
            // (~1e-4 px) of a triangle edge: it goes to the neighbouring superpixel, which
            // textures it from nearly the same place. So a handful of channels may be a step
            // over, never more than one in ten thousand nor any pixel far off.
            EXPECT_LE(over * 10000, pixels[0].size())
                << what << ": " << over << " channels over 1/255";
            EXPECT_LE(worstPixel, 4) << what;
            double worstVertex = 0;
            for (size_t layer = 0; layer < 4; ++layer) {
                const auto& cpu = warped[0][layer];
                const auto& gpu = warped[1][layer];
                ASSERT_EQ(cpu.size(), gpu.size()) << what << ", layer " << layer;
                for (size_t i = 0; i < cpu.size(); ++i)
                    for (size_t c = 0; c < 2; ++c)
                        worstVertex =
                            std::max(worstVertex, double(std::abs(cpu[i][c] - gpu[i][c])));
                vertices += cpu.size();
            }
            EXPECT_LE(worstVertex, 1e-3) << what;
            std::printf(
                "[ warp ] %-9s %-12s largest difference %d/255 (%zu channels over 1/255), "
                "%.2g px\n",
                renderer::modeName(mode), test.name.c_str(), worstPixel, over, worstVertex);
        }
    EXPECT_GT(vertices, 0u) << "no SWARP superpixel drawn: the test compares nothing";
}

// A renderer opened to solve on the CPU decodes and uploads no device-solve data: the same
// pixels as the CPU solve of one that has it, fewer bytes per resident view, and a frame that
// asks for the device solve is refused with a message that says why.
TEST_F(WarpOnDeviceTest, CpuOnlyRendererHoldsNoOperators) {
    ASSERT_TRUE(rendererCapture().error.empty()) << rendererCapture().error;
    std::array<uint64_t, 2> bytes{};
    std::array<std::vector<uint8_t>, 2> pixels;
    for (int withDevice = 0; withDevice < 2; ++withDevice) {
        renderer::RendererOptions options;
        options.warpSolve = withDevice ? renderer::WarpSolve::Device : renderer::WarpSolve::Cpu;
        auto opened = renderer::Renderer::open(device(), rendererCapture().package, options);
        ASSERT_TRUE(opened.ok()) << opened.error().message;
        renderer::Renderer& r = **opened;
        renderer::RenderSettings settings{RenderMode::SWarp};
        settings.warpSolve = renderer::WarpSolve::Cpu;
        auto out = r.renderToPixels(r.testCameras().front().camera, settings);
        ASSERT_TRUE(out.ok()) << out.error().message;
        pixels[size_t(withDevice)] = std::move(*out);
        ASSERT_GT(r.lastStats().residentViews, 0);
        bytes[size_t(withDevice)] =
            r.lastStats().gpuBytesResident / uint64_t(r.lastStats().residentViews);
        if (!withDevice) {
            settings.warpSolve = renderer::WarpSolve::Device;
            auto refused = r.renderToPixels(r.testCameras().front().camera, settings);
            ASSERT_FALSE(refused.ok());
            EXPECT_NE(refused.error().message.find("opened to solve on the CPU"), std::string::npos)
                << refused.error().message;
        }
    }
    EXPECT_EQ(pixels[0], pixels[1]);
    EXPECT_LT(bytes[0] * 3, bytes[1] * 2) << bytes[0] << " against " << bytes[1];
    std::printf("[ warp ] GPU bytes per resident view: %llu without the device solve's data, %llu with\n",
                (unsigned long long)bytes[0], (unsigned long long)bytes[1]);
}

}  // namespace
