// The frame core (tessera::frame) on the renderer tests' package, without a GPU: the view
// choice by the spatial index is the scan's, the uniforms carry the frame's cameras and
// settings, and the label image interleaves the owners with the seam fill's.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "RendererTestCapture.h"
#include "tessera/frame/FrameUniforms.h"
#include "tessera/frame/SeamFill.h"
#include "tessera/frame/TestCamera.h"
#include "tessera/frame/ViewChooser.h"
#include "tessera/frame/ViewData.h"
#include "tessera/ibr/PackageCamera.h"

namespace tessera::frame {
namespace {

struct Opened {
    std::optional<format::PackageReader> reader;
    std::vector<ibr::Camera> cameras;
};

Opened openPackage() {
    Opened out;
    auto reader = format::PackageReader::open(rendererCapture().package);
    EXPECT_TRUE(reader.ok()) << reader.error().message;
    if (!reader) return out;
    out.reader.emplace(std::move(*reader));
    for (uint32_t v = 0; v < out.reader->viewCount(); ++v)
        out.cameras.push_back(ibr::cameraFromRecord(*out.reader->camera(v)));
    return out;
}

TEST(FrameCore, RankAllByTheIndexIsTheScanOverEveryView) {
    ASSERT_TRUE(rendererCapture().error.empty()) << rendererCapture().error;
    const Opened p = openPackage();
    ASSERT_TRUE(p.reader);
    const ViewChooser chooser(*p.reader, p.cameras, 1.0);
    EXPECT_EQ(chooser.viewCount(), p.cameras.size());
    EXPECT_GT(chooser.spacing(), 0);
    const int layers = chooser.defaultLayerCount();
    EXPECT_TRUE(layers == 4 || layers == 8);
    auto tests = testCamerasOf(*p.reader);
    ASSERT_TRUE(tests.ok()) << tests.error().message;
    ASSERT_EQ(tests->size(), 3u);
    std::vector<int> all;
    for (int v = 0; v < int(p.cameras.size()); ++v) all.push_back(v);
    for (const TestCamera& t : *tests)
        for (int count : {1, 2, 4}) {
            const std::vector<int> indexed = chooser.rankAll(t.camera, count);
            EXPECT_EQ(indexed, chooser.rank(t.camera, all, count)) << t.name << ", " << count;
            EXPECT_EQ(int(indexed.size()), std::min<int>(count, int(all.size())));
        }
    // A view left out of `usable` is never chosen.
    const std::vector<int> without0 = chooser.rankAll((*tests)[0].camera, 4, [](int v) { return v != 0; });
    EXPECT_EQ(std::count(without0.begin(), without0.end(), 0), 0);
}

TEST(FrameCore, UniformsCarryTheCamerasAndSettings) {
    ASSERT_TRUE(rendererCapture().error.empty()) << rendererCapture().error;
    const Opened p = openPackage();
    ASSERT_TRUE(p.reader);
    auto v0 = loadViewData(*p.reader, 0, nullptr, false);
    auto v1 = loadViewData(*p.reader, 1, nullptr, false);
    ASSERT_TRUE(v0.ok() && v1.ok());
    const std::vector<const ViewData*> layers{v0->get(), v1->get()};
    const std::vector<std::array<float, 3>> exposures{{0.5f, 1.0f, 2.0f}, {1.0f, 1.0f, 1.0f}};
    RenderSettings settings;
    settings.labelTint = true;
    const gpu::FrameUniforms u = frameUniforms(p.cameras[2], 64, 48, 2.0, settings, layers, exposures);
    EXPECT_EQ(u.viewport, (gpu::vec4{64.0f, 48.0f, 2e-3f, 2.0f}));
    EXPECT_EQ(u.blend[2], 3.0f);  // blendViews
    EXPECT_EQ(u.blend[3], 1.0f);  // label tint
    EXPECT_EQ(u.layers[0].exposure, (gpu::vec4{0.5f, 1.0f, 2.0f, 1.0f}));
    EXPECT_EQ(u.layers[0].size[0], float(p.cameras[0].width()));
    const Eigen::Vector3d c1 = p.cameras[1].centre();
    EXPECT_EQ(u.layers[1].centre, (gpu::vec4{float(c1.x()), float(c1.y()), float(c1.z()), 0.0f}));
    settings.exposureAgreement = false;
    const gpu::FrameUniforms plain = frameUniforms(p.cameras[2], 64, 48, 2.0, settings, layers, exposures);
    EXPECT_EQ(plain.layers[0].exposure, (gpu::vec4{1.0f, 1.0f, 1.0f, 1.0f}));
    const auto drawn = planarSuperpixelsDrawn(layers, RenderMode::FPlan);
    EXPECT_EQ(drawn[0], (*v0)->modes[size_t(RenderMode::FPlan)].fplanCount +
                            (*v1)->modes[size_t(RenderMode::FPlan)].fplanCount);
    EXPECT_EQ(drawn[1] + drawn[2] + drawn[3], 0u);  // FPLAN mode draws FPLAN only
}

TEST(FrameCore, LabelTexelsInterleaveOwnersAndSeamFringes) {
    ASSERT_TRUE(rendererCapture().error.empty()) << rendererCapture().error;
    const Opened p = openPackage();
    ASSERT_TRUE(p.reader);
    auto view = loadViewData(*p.reader, 0, nullptr, false);
    ASSERT_TRUE(view.ok()) << view.error().message;
    const ViewData& d = **view;
    const std::vector<uint32_t> texels = labelTexels(d);
    ASSERT_EQ(texels.size(), size_t(d.width) * d.height * 2);
    ASSERT_EQ(d.seamOwners.size(), d.labelIds.size());
    size_t fringes = 0;
    for (size_t i = 0; i < d.labelIds.size(); ++i) {
        EXPECT_EQ(texels[2 * i], d.labelIds[i]);
        EXPECT_EQ(texels[2 * i + 1], d.seamOwners[i]);
        fringes += d.seamOwners[i] != kNoSeamOwner;
    }
    EXPECT_GT(fringes, 0u);
    EXPECT_FALSE(d.quads.empty());
}

}  // namespace
}  // namespace tessera::frame
