// Renderer::setViewLabels: new labels for a view change what the next frame draws and
// tints, exactly as a renderer opened on a package saved with those labels renders it —
// both for a view already resident on the GPU and for one not decoded yet — and bad input
// is an error that changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "RendererTestCapture.h"
#include "tessera/editor/LabelSave.h"
#include "tessera/format/PackageReader.h"
#include "tessera/renderer/Renderer.h"
#include "vulkan/VulkanFixture.h"

namespace fs = std::filesystem;
using namespace tessera;

namespace {

class Relabel : public vk::test::VulkanFixture {
protected:
    void SetUp() override {
        VulkanFixture::SetUp();
        if (IsSkipped() || HasFatalFailure()) return;
        ASSERT_TRUE(rendererCapture().error.empty()) << rendererCapture().error;
    }
    std::unique_ptr<renderer::Renderer> open(const fs::path& package) {
        auto r = renderer::Renderer::open(device(), package);
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
        return r.ok() ? std::move(r).value() : nullptr;
    }
};

struct Difference {
    size_t pixels = 0;  // pixels whose RGB differ by more than 2 in some channel
    double meanAbs = 0;
    int maxAbs = 0;
};

Difference compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    Difference d;
    double sum = 0;
    for (size_t p = 0; p + 3 < a.size() && p + 3 < b.size(); p += 4) {
        int worst = 0;
        for (size_t c = 0; c < 3; ++c) {
            const int e = std::abs(int(a[p + c]) - int(b[p + c]));
            worst = std::max(worst, e);
            sum += e;
        }
        d.maxAbs = std::max(d.maxAbs, worst);
        d.pixels += worst > 2 ? 1 : 0;
    }
    d.meanAbs = sum / double(std::max<size_t>(1, a.size() / 4 * 3));
    return d;
}

TEST_F(Relabel, NewLabelsRenderAsASavedPackage) {
    const fs::path package = rendererCapture().package;
    auto reader = format::PackageReader::open(package);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    auto r = open(package);
    ASSERT_TRUE(r);
    const ibr::Camera& c = r->testCameras()[0].camera;
    const ibr::Camera camera(c.intrinsics().scaled(160, 112), c.rotation(), c.translation());
    const renderer::RenderSettings tinted{renderer::RenderMode::Selective, true, true};
    auto before = r->renderToPixels(camera, tinted);
    ASSERT_TRUE(before.ok()) << before.error().message;
    const int nearest = r->lastStats().viewsUsed[0];
    ASSERT_GE(nearest, 0);

    // Every label of the nearest view (resident now) moves on by one: FPLAN -> PLAN -> SWARP -> FPLAN.
    std::vector<std::vector<uint8_t>> labels;
    for (uint32_t v = 0; v < reader->viewCount(); ++v) {
        auto l = reader->labels(v);
        ASSERT_TRUE(l.ok());
        labels.push_back(*l);
    }
    for (uint8_t& l : labels[size_t(nearest)]) l = uint8_t((l + 1) % 3);
    ASSERT_TRUE(r->setViewLabels(uint32_t(nearest), labels[size_t(nearest)]).ok());
    auto after = r->renderToPixels(camera, tinted);
    ASSERT_TRUE(after.ok()) << after.error().message;

    const fs::path saved = fs::path(TESSERA_TEST_OUTPUT_DIR) / "renderer" / "relabelled.tpk";
    ASSERT_TRUE(editor::saveWithLabels(*reader, package, labels, saved).ok());
    auto reference = open(saved);
    ASSERT_TRUE(reference);
    auto expected = reference->renderToPixels(camera, tinted);
    ASSERT_TRUE(expected.ok()) << expected.error().message;

    const Difference changed = compare(*before, *after), same = compare(*after, *expected);
    std::cout << "relabelled view " << nearest << ": " << changed.pixels << " of " << before->size() / 4
              << " pixels changed; against the saved package mean " << same.meanAbs << ", max " << same.maxAbs
              << ", " << same.pixels << " pixels off by > 2\n";
    EXPECT_GT(changed.pixels, before->size() / 4 / 20) << "the tint did not follow the new labels";
    EXPECT_LT(same.meanAbs, 0.05);
    EXPECT_LE(same.pixels, before->size() / 4 / 500);

    // A renderer given every view's new labels before it decoded any renders the same.
    for (auto& view : labels)
        for (uint8_t& l : view) l = uint8_t((l + 2) % 3);
    ASSERT_TRUE(editor::saveWithLabels(*reader, package, labels, saved).ok());
    auto fresh = open(package);
    ASSERT_TRUE(fresh);
    for (uint32_t v = 0; v < labels.size(); ++v) ASSERT_TRUE(fresh->setViewLabels(v, labels[v]).ok());
    auto freshPixels = fresh->renderToPixels(camera, tinted);
    ASSERT_TRUE(freshPixels.ok());
    reference = open(saved);
    ASSERT_TRUE(reference);
    expected = reference->renderToPixels(camera, tinted);
    ASSERT_TRUE(expected.ok());
    const Difference fromStart = compare(*freshPixels, *expected);
    EXPECT_LT(fromStart.meanAbs, 0.05);
    EXPECT_LE(fromStart.pixels, before->size() / 4 / 500);
}

TEST_F(Relabel, BadLabelsAreErrorsAndChangeNothing) {
    auto r = open(rendererCapture().package);
    ASSERT_TRUE(r);
    const ibr::Camera& c = r->testCameras()[0].camera;
    const ibr::Camera camera(c.intrinsics().scaled(160, 112), c.rotation(), c.translation());
    const renderer::RenderSettings tinted{renderer::RenderMode::Selective, true, true};
    auto before = r->renderToPixels(camera, tinted);
    ASSERT_TRUE(before.ok());
    const int nearest = r->lastStats().viewsUsed[0];
    auto reader = format::PackageReader::open(rendererCapture().package);
    ASSERT_TRUE(reader.ok());
    auto labels = reader->labels(uint32_t(nearest));
    ASSERT_TRUE(labels.ok());

    const auto noView = r->setViewLabels(999, *labels);
    ASSERT_FALSE(noView.ok());
    EXPECT_NE(noView.error().message.find("no view 999"), std::string::npos) << noView.error().message;
    std::vector<uint8_t> shorter(labels->begin(), labels->end() - 1);
    const auto count = r->setViewLabels(uint32_t(nearest), shorter);
    ASSERT_FALSE(count.ok());
    EXPECT_NE(count.error().message.find("labels for"), std::string::npos) << count.error().message;
    std::vector<uint8_t> outOfRange = *labels;
    outOfRange[0] = 7;
    for (size_t i = 1; i < outOfRange.size(); ++i) outOfRange[i] = uint8_t((outOfRange[i] + 1) % 3);
    const auto value = r->setViewLabels(uint32_t(nearest), outOfRange);
    ASSERT_FALSE(value.ok());
    EXPECT_NE(value.error().message.find("label 7"), std::string::npos) << value.error().message;

    auto after = r->renderToPixels(camera, tinted);
    ASSERT_TRUE(after.ok());
    EXPECT_EQ(compare(*before, *after).maxAbs, 0);
}

}  // namespace
