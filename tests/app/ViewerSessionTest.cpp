// The window's session logic without a window: jump to the nearest view, record a path
// (keyframes every half second), save and load it, and play it back through the camera.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>

#include "tessera/app/ViewerSession.h"

namespace tessera::app {
namespace {

namespace fs = std::filesystem;

// Only views(): the session never renders.
class ViewsOnly : public renderer::Renderer {
public:
    ViewsOnly() {
        const ibr::Intrinsics in{100, 100, 80, 60, 160, 120};
        for (int i = 0; i < 3; ++i)
            m_views.push_back({fmt::format("v{}", 2 - i),  // names in reverse order of x
                               ibr::Camera(in, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-2.0 * i, 0, 0))});
    }
    const std::vector<renderer::ViewInfo>& views() const override { return m_views; }
    const std::vector<renderer::TestCamera>& testCameras() const override { return m_tests; }
    int viewsPerFrame() const override { return 4; }
    std::vector<std::string> failedViews() const override { return {}; }
    void prefetch(const ibr::Camera&) override {}
    Status waitForViews(const ibr::Camera&) override { return {}; }
    Status recordFrame(VkCommandBuffer, const ibr::Camera&, const renderer::RenderSettings&) override { return {}; }
    VkImage outputImage() const override { return VK_NULL_HANDLE; }
    VkImageView outputView() const override { return VK_NULL_HANDLE; }
    renderer::FrameStats lastStats() const override { return {}; }
    Result<std::vector<uint8_t>> renderToPixels(const ibr::Camera&, const renderer::RenderSettings&) override {
        return makeError("not here");
    }

private:
    std::vector<renderer::ViewInfo> m_views;
    std::vector<renderer::TestCamera> m_tests;
};

TEST(ViewerSession, StartsAtTheFirstViewByNameAndJumpsToTheNearest) {
    ViewsOnly views;
    ViewerSession session(views, {});
    // v0 (by name) is the view at x = 4.
    EXPECT_LT((session.camera(160, 120).centre() - Eigen::Vector3d(4, 0, 0)).norm(), 1e-12);
    shell::FlyInput left;
    left.right = -1;
    session.update(left, 1.6);  // speed: 2 units/s (the views' spacing) -> x = 0.8
    session.jumpToNearestView();
    EXPECT_LT((session.camera(160, 120).centre() - Eigen::Vector3d(0, 0, 0)).norm(), 1e-12);
    session.reset();
    EXPECT_LT((session.camera(160, 120).centre() - Eigen::Vector3d(4, 0, 0)).norm(), 1e-12);
}

TEST(ViewerSession, RecordSaveLoadPlay) {
    ViewsOnly views;
    ViewerSession session(views, {});
    session.toggleRecording();
    shell::FlyInput forward;
    forward.forward = 1;
    for (int i = 0; i < 20; ++i) session.update(forward, 0.1);  // 2 s: keyframes at 0, 0.5, ... 2.0
    session.toggleRecording();
    ASSERT_GE(session.path().keyframes().size(), 4u);
    const double recorded = session.path().duration();
    EXPECT_NEAR(recorded, 2.0, 0.11);

    const fs::path file = fs::path(TESSERA_TEST_OUTPUT_DIR) / "viewer-session" / "recorded.json";
    fs::create_directories(file.parent_path());
    ASSERT_TRUE(session.savePath(file.string()).ok());

    ViewerSession other(views, {});
    ASSERT_TRUE(other.loadPath(file.string()).ok());
    EXPECT_EQ(other.path().keyframes().size(), session.path().keyframes().size());
    other.play();
    EXPECT_TRUE(other.playing());
    const Eigen::Vector3d start = other.camera(160, 120).centre();
    EXPECT_LT((start - session.path().keyframes().front().position).norm(), 1e-9);
    other.update({}, recorded / 2);
    const Eigen::Vector3d middle = other.camera(160, 120).centre();
    EXPECT_GT(middle.z(), start.z() + 0.5);  // moved forward (+z) along the recording
    other.update({}, recorded);  // past the end: stops at the last keyframe
    EXPECT_FALSE(other.playing());
    EXPECT_LT((other.camera(160, 120).centre() - session.path().keyframes().back().position).norm(), 1e-9);

    EXPECT_FALSE(other.loadPath((file.parent_path() / "missing.json").string()).ok());
}

TEST(ViewerSession, PlayWithoutAPathPlaysTheDefaultWalkthrough) {
    ViewsOnly views;
    ViewerSession session(views, {});
    session.play();
    ASSERT_TRUE(session.playing());
    EXPECT_DOUBLE_EQ(session.path().duration(), 4.0);
}

}  // namespace
}  // namespace tessera::app
