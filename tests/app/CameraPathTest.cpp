// CameraPath: JSON round trip, interpolation that hits its keyframes and is smooth, errors
// that name the file and the key, and the default and free-viewpoint walkthroughs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "tessera/ibr/CameraPath.h"

namespace tessera::ibr {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "camera-path";
    fs::create_directories(dir);
    return dir / name;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

// A camera at `centre` looking along +z rotated by `yaw` radians about the y axis.
Camera cameraAt(const Eigen::Vector3d& centre, double yaw, double fy = 400) {
    Intrinsics in{fy, fy, 320, 240, 640, 480};
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return Camera(in, r, -r * centre);
}

std::vector<PathView> rowOfViews() {
    // Deliberately not in name order.
    return {{"view_c", cameraAt({2, 0, 0}, 0.2)},
            {"view_a", cameraAt({0, 0, 0}, 0.0)},
            {"view_d", cameraAt({3, 0.5, 0}, 0.3)},
            {"view_b", cameraAt({1, 0, 0.2}, 0.1)}};
}

CameraPath threeKeyframes() {
    std::vector<CameraKeyframe> k(3);
    k[0].position = {0, 0, 0};
    k[1].position = {1, 1, 0};
    k[1].time = 1.5;
    k[1].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
    k[1].fovYDegrees = 50;
    k[2].position = {3, 0, 1};
    k[2].time = 4;
    k[2].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()));
    auto path = CameraPath::fromKeyframes(k);
    EXPECT_TRUE(path.ok());
    return *path;
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return a.angularDistance(b);
}

TEST(CameraPath, JsonRoundTripThroughAFile) {
    const CameraPath path = threeKeyframes();
    const fs::path file = scratch("round-trip.json");
    ASSERT_TRUE(path.save(file).ok());
    auto loaded = CameraPath::load(file);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->keyframes().size(), path.keyframes().size());
    for (size_t i = 0; i < path.keyframes().size(); ++i) {
        const auto& a = path.keyframes()[i];
        const auto& b = loaded->keyframes()[i];
        EXPECT_EQ(a.time, b.time);
        EXPECT_EQ(a.fovYDegrees, b.fovYDegrees);
        EXPECT_EQ(a.position, b.position);
        EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
    }
    EXPECT_EQ(loaded->toJson(), path.toJson());
}

TEST(CameraPath, InterpolationHitsEveryKeyframe) {
    const CameraPath path = threeKeyframes();
    for (const auto& k : path.keyframes()) {
        const CameraKeyframe s = path.sample(k.time);
        EXPECT_LT((s.position - k.position).norm(), 1e-12);
        EXPECT_LT(angleBetween(s.orientation, k.orientation), 1e-9);
        EXPECT_NEAR(s.fovYDegrees, k.fovYDegrees, 1e-9);
    }
    // Clamped outside the path.
    EXPECT_EQ(path.sample(-5).position, path.keyframes().front().position);
    EXPECT_EQ(path.sample(50).position, path.keyframes().back().position);
}

TEST(CameraPath, InterpolationIsSmooth) {
    const CameraPath path = threeKeyframes();
    // Velocity (finite differences) is continuous across the middle keyframe, and no step
    // in position or orientation is large compared with the step in time.
    const double t = path.keyframes()[1].time;
    const double e = 1e-5;
    const Eigen::Vector3d before = (path.sample(t).position - path.sample(t - e).position) / e;
    const Eigen::Vector3d after = (path.sample(t + e).position - path.sample(t).position) / e;
    EXPECT_LT((before - after).norm(), 1e-3 * std::max(1.0, before.norm()));
    const double dt = 0.01;
    for (double time = path.startTime(); time + dt <= path.endTime(); time += dt) {
        const auto a = path.sample(time), b = path.sample(time + dt);
        EXPECT_LT((a.position - b.position).norm(), 0.05) << time;
        EXPECT_LT(angleBetween(a.orientation, b.orientation), 0.02) << time;
        EXPECT_NEAR(a.orientation.norm(), 1.0, 1e-9);
    }
    // Orientation turns at a continuous rate across the middle keyframe too (squad).
    const double wBefore = angleBetween(path.sample(t - e).orientation, path.sample(t).orientation) / e;
    const double wAfter = angleBetween(path.sample(t).orientation, path.sample(t + e).orientation) / e;
    EXPECT_NEAR(wBefore, wAfter, 0.02 * std::max(1.0, wBefore));
}

TEST(CameraPath, CameraOfAKeyframeReproducesTheInputCamera) {
    const Camera input = cameraAt({1, 2, 3}, 0.7, 350);
    const CameraKeyframe k = keyframeFromCamera(input, 0);
    const Camera back = cameraFromKeyframe(k, input.width(), input.height());
    EXPECT_LT((back.centre() - input.centre()).norm(), 1e-12);
    EXPECT_LT((back.rotation() - input.rotation()).norm(), 1e-12);
    EXPECT_NEAR(back.intrinsics().fy, 350, 1e-9);
}

TEST(CameraPath, BadJsonAndKeysAreNamedInErrors) {
    const fs::path file = scratch("bad.json");
    struct Case {
        std::string text;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {"{ not json", "not valid JSON"},
        {"[1, 2]", "expected a JSON object"},
        {"{}", "keyframes: missing"},
        {R"({"keyframes": []})", "keyframes: expected a non-empty array"},
        {R"({"version": 7, "keyframes": [{}]})", "version: unsupported"},
        {R"({"keyframes": [{"time": 0, "fov_y": 60, "orientation": [1,0,0,0]}]})",
         "keyframes[0].position: missing"},
        {R"({"keyframes": [{"time": 0, "fov_y": 60, "position": [1,2], "orientation": [1,0,0,0]}]})",
         "keyframes[0].position: expected an array of 3 numbers"},
        {R"({"keyframes": [{"time": "x", "fov_y": 60, "position": [1,2,3], "orientation": [1,0,0,0]}]})",
         "keyframes[0].time: expected a number"},
        {R"({"keyframes": [{"time": 0, "fov_y": 200, "position": [1,2,3], "orientation": [1,0,0,0]}]})",
         "fov_y 200 is outside"},
        {R"({"keyframes": [{"time": 0, "fov_y": 60, "position": [0,0,0], "orientation": [0,0,0,0]}]})",
         "zero quaternion"},
        {R"({"keyframes": [{"time": 1, "fov_y": 60, "position": [0,0,0], "orientation": [1,0,0,0]},
                           {"time": 1, "fov_y": 60, "position": [1,0,0], "orientation": [1,0,0,0]}]})",
         "keyframe 1: time 1 is not after"},
        {R"({"keyframes": [{"time": 0, "fov_y": 60, "position": [1e300,0,0], "orientation": [1,0,0,0]}]})",
         "keyframe 0: position (1e+300, 0, 0) is absurd"},
        {R"({"keyframes": [{"time": 1e12, "fov_y": 60, "position": [0,0,0], "orientation": [1,0,0,0]}]})",
         "keyframe 0: time 1e+12 s is absurd"},
    };
    for (const Case& c : cases) {
        writeText(file, c.text);
        auto path = CameraPath::load(file);
        ASSERT_FALSE(path.ok()) << c.text;
        EXPECT_NE(path.error().message.find(file.string()), std::string::npos)
            << path.error().message;
        EXPECT_NE(path.error().message.find(c.expected), std::string::npos)
            << path.error().message << " (expected '" << c.expected << "')";
    }
    auto missing = CameraPath::load(scratch("does-not-exist.json"));
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("does-not-exist.json"), std::string::npos);
}

TEST(CameraPath, DefaultPathPassesThroughTheInputViewsInNameOrder) {
    auto path = defaultPath(rowOfViews(), 2.0);
    ASSERT_TRUE(path.ok()) << path.error().message;
    ASSERT_EQ(path->keyframes().size(), 4u);
    EXPECT_DOUBLE_EQ(path->duration(), 6.0);
    std::vector<PathView> sorted = rowOfViews();
    std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.name < b.name; });
    for (size_t i = 0; i < sorted.size(); ++i) {
        const Camera c = path->cameraAt(2.0 * static_cast<double>(i), 640, 480);
        EXPECT_LT((c.centre() - sorted[i].camera.centre()).norm(), 1e-9) << sorted[i].name;
        EXPECT_LT((c.rotation() - sorted[i].camera.rotation()).norm(), 1e-9) << sorted[i].name;
        EXPECT_NEAR(c.intrinsics().fy, sorted[i].camera.intrinsics().fy, 1e-9);
    }
    EXPECT_EQ(path->frameCount(30), 181);
    EXPECT_FALSE(defaultPath({}).ok());
}

TEST(CameraPath, FreeViewpointPathLeavesTheInputPathSideways) {
    auto base = defaultPath(rowOfViews());
    auto free = freeViewpointPath(rowOfViews(), 0.5);
    ASSERT_TRUE(base.ok() && free.ok());
    // Same ends, a different middle.
    EXPECT_LT((free->sample(free->startTime()).position - base->keyframes().front().position).norm(), 1e-12);
    EXPECT_LT((free->sample(free->endTime()).position - base->keyframes().back().position).norm(), 1e-12);
    double farthest = 0;
    for (double t = base->startTime(); t <= base->endTime(); t += 0.1) {
        const Eigen::Vector3d off = free->sample(t).position - base->sample(t).position;
        farthest = std::max(farthest, off.norm());
    }
    EXPECT_GT(farthest, 0.3);  // half of the ~1-unit spacing between views
    EXPECT_LT(farthest, 1.0);
}
// Frame counts of long paths do not overflow: they saturate, and the viewer refuses them.
TEST(CameraPath, FrameCountOfAHugeDurationSaturates) {
    CameraKeyframe a, b;
    b.time = 1e9;
    b.position = Eigen::Vector3d(1, 0, 0);
    auto path = CameraPath::fromKeyframes({a, b});
    ASSERT_TRUE(path.ok()) << path.error().message;
    EXPECT_EQ(path->frameCount(30), int64_t{30'000'000'001});
    EXPECT_EQ(path->frameCount(1e300), std::numeric_limits<int64_t>::max());
}

}  // namespace
}  // namespace tessera::ibr
