#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <set>

#include "PipelineTestUtil.h"
#include "bake/Bake.h"
#include "import/CaptureImport.h"
#include "import/Undistort.h"
#include "colmap/CameraModels.h"
#include "tessera/core/Progress.h"

using namespace tessera;
using namespace tessera::baker;
namespace fs = std::filesystem;

namespace {

class Import : public ::testing::Test {
protected:
    void SetUp() override { Progress::setQuiet(true); }
};

void expectError(const Result<Capture>& r, const std::string& a, const std::string& b = "") {
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(a), std::string::npos) << r.error().message;
    if (!b.empty()) {
        EXPECT_NE(r.error().message.find(b), std::string::npos) << r.error().message;
    }
}

}  // namespace

TEST_F(Import, ReadsATinyCapture) {
    fs::path dir = pipeline_test::makeTinyCapture("tiny");
    auto capture = importCapture(dir, {});
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    ASSERT_EQ(capture->views.size(), 3u);
    EXPECT_EQ(capture->views[0].name, "img0.png");
    EXPECT_EQ(capture->views[0].image.cols, 64);
    EXPECT_TRUE(capture->heldOut.empty());
}

TEST_F(Import, MaxSizeScalesImagesAndIntrinsics) {
    fs::path dir = pipeline_test::makeTinyCapture("maxsize");
    ImportOptions options;
    options.maxSize = 32;
    auto capture = importCapture(dir, options);
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    const auto& v = capture->views[0];
    EXPECT_EQ(v.image.cols, 32);
    EXPECT_EQ(v.image.rows, 24);
    EXPECT_DOUBLE_EQ(v.camera.intrinsics().fx, 30);
    EXPECT_DOUBLE_EQ(v.camera.intrinsics().cx, 16);
}

TEST_F(Import, HoldoutPolicies) {
    std::vector<std::string> names;
    for (int i = 0; i < 17; ++i) names.push_back(fmt::format("{:02d}.jpg", i));
    auto every8 = heldOutNames(names, "every8");
    ASSERT_TRUE(every8.ok());
    EXPECT_EQ(*every8, (std::vector<std::string>{"00.jpg", "08.jpg", "16.jpg"}));
    EXPECT_TRUE(heldOutNames(names, "none")->empty());
    EXPECT_EQ(*heldOutNames(names, "03.jpg,01.jpg"), (std::vector<std::string>{"01.jpg", "03.jpg"}));
    EXPECT_FALSE(heldOutNames(names, "nope.jpg").ok());

    fs::path dir = pipeline_test::makeTinyCapture("holdout", 4);
    ImportOptions options;
    options.holdout = "img2.png";
    auto capture = importCapture(dir, options);
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    EXPECT_EQ(capture->views.size(), 3u);
    ASSERT_EQ(capture->heldOut.size(), 1u);
    EXPECT_EQ(capture->heldOut[0].name, "img2.png");
    EXPECT_TRUE(capture->heldOut[0].imagePath.is_absolute());
}

TEST_F(Import, MissingPiecesAreNamed) {
    expectError(importCapture("/nonexistent/capture", {}), "/nonexistent/capture", "not a capture folder");
    fs::path dir = pipeline_test::makeTinyCapture("missing");
    fs::remove(dir / "images" / "img1.png");
    expectError(importCapture(dir, {}), "img1.png", "missing image");
    fs::remove_all(dir / "images");
    expectError(importCapture(dir, {}), "no images/");
    fs::path dir2 = pipeline_test::makeTinyCapture("nosparse");
    fs::remove_all(dir2 / "sparse");
    expectError(importCapture(dir2, {}), "no sparse/");
}

TEST_F(Import, ImageSizeMustMatchItsCamera) {
    fs::path dir = pipeline_test::makeTinyCapture("size");
    cv::imwrite((dir / "images" / "img0.png").string(), cv::Mat(40, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
    expectError(importCapture(dir, {}), "img0.png", "64x40");
}

TEST_F(Import, CorruptImageAndMalformedModel) {
    fs::path dir = pipeline_test::makeTinyCapture("corrupt");
    std::ofstream(dir / "images" / "img0.png") << "not a png";
    expectError(importCapture(dir, {}), "img0.png");
    fs::path dir2 = pipeline_test::makeTinyCapture("malformed");
    std::ofstream(dir2 / "sparse" / "cameras.txt") << "1 PINHOLE 64 48 60 60\n";
    expectError(importCapture(dir2, {}), "cameras.txt", ":1:");
}

TEST_F(Import, EmptyModelIsAnError) {
    fs::path dir = pipeline_test::makeTinyCapture("empty");
    colmap::Model model;
    colmap::Camera cam;
    cam.id = 1;
    cam.width = 64;
    cam.height = 48;
    cam.params = {60, 60, 32, 24};
    model.cameras[1] = cam;
    ASSERT_TRUE(colmap::writeModel(model, dir / "sparse", colmap::ModelFormat::Text).ok());
    expectError(importCapture(dir, {}), "no registered images");
}

TEST_F(Import, FailedBakeLeavesNoPackage) {
    fs::path dir = pipeline_test::makeTinyCapture("nopackage");
    fs::remove(dir / "images" / "img2.png");
    fs::path out = pipeline_test::scratch("nopackage-out") / "scene.tpk";
    auto report = bakeCapture(dir, out, BakeOptions{});
    ASSERT_FALSE(report.ok());
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(fs::is_empty(out.parent_path()));
}

TEST_F(Import, UndistortionInvertsTheModel) {
    colmap::Camera cam;
    cam.id = 1;
    cam.model = colmap::CameraModel::SimpleRadial;
    cam.width = 640;
    cam.height = 480;
    cam.params = {500, 320, 240, -0.12};
    ASSERT_TRUE(checkSupported(cam).ok());
    // A distorted observation moves to where a pinhole camera with the same intrinsics sees it.
    const Eigen::Vector2d normalized(0.4, -0.3);
    const Eigen::Vector2d distorted = colmap::projectNormalized(cam, normalized);
    // A barrel lens pushes the photo's edges outwards: the undistorted frame grows to hold
    // what the photo sees beyond its own size, the principal point moving with its corner.
    const ibr::Intrinsics undistorted = undistortedIntrinsics(cam);
    EXPECT_GT(undistorted.width, 640);
    EXPECT_GT(undistorted.height, 480);
    EXPECT_LE(undistorted.width, 800);
    EXPECT_GT(undistorted.cx, 320);
    EXPECT_EQ(undistorted.fx, 500);
    const Eigen::Vector2d pinhole = undistortPoint(distorted, cam, undistorted);
    EXPECT_NEAR(pinhole.x(), 500 * 0.4 + undistorted.cx, 1e-6);
    EXPECT_NEAR(pinhole.y(), 500 * -0.3 + undistorted.cy, 1e-6);
    // And the image remap puts a distorted dot at its pinhole place.
    cv::Mat image(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
    cv::circle(image, cv::Point(static_cast<int>(distorted.x()), static_cast<int>(distorted.y())), 3,
               cv::Scalar(255, 255, 255), -1);
    auto out = undistortImage(image, cam);
    ASSERT_TRUE(out.ok());
    cv::Mat grey;
    cv::cvtColor(*out, grey, cv::COLOR_BGR2GRAY);
    cv::Point maxAt;
    cv::minMaxLoc(grey, nullptr, nullptr, nullptr, &maxAt);
    EXPECT_NEAR(maxAt.x, pinhole.x(), 3);
    EXPECT_NEAR(maxAt.y, pinhole.y(), 3);

    cam.params = {500, 320, 240};  // wrong parameter count
    EXPECT_FALSE(checkSupported(cam).ok());
}

// A pincushion lens pulls the photo's edges inwards: the undistorted image is cut to the
// pixels that see into the photo, so none of it is the black of no photo, and a point keeps
// its place in the cut frame.
TEST_F(Import, UndistortionCutsTheFrameToThePhoto) {
    for (colmap::CameraModel model : {colmap::CameraModel::SimpleRadial, colmap::CameraModel::OpenCV}) {
        colmap::Camera cam;
        cam.id = 1;
        cam.model = model;
        cam.width = 640;
        cam.height = 480;
        cam.params = model == colmap::CameraModel::SimpleRadial
                         ? std::vector<double>{500, 320, 240, 0.08}
                         : std::vector<double>{500, 505, 316, 244, 0.08, 0.01, 0.001, -0.001};
        const ibr::Intrinsics k = undistortedIntrinsics(cam);
        EXPECT_LT(k.width, 640);
        EXPECT_LT(k.height, 480);
        EXPECT_GT(k.width, 560);
        EXPECT_GT(k.height, 420);
        const cv::Mat white(480, 640, CV_8UC3, cv::Scalar(255, 255, 255));
        auto out = undistortImage(white, cam);
        ASSERT_TRUE(out.ok());
        ASSERT_EQ(out->cols, k.width);
        ASSERT_EQ(out->rows, k.height);
        cv::Mat grey;
        cv::cvtColor(*out, grey, cv::COLOR_BGR2GRAY);
        double darkest = 0;
        cv::minMaxLoc(grey, &darkest);
        EXPECT_GT(darkest, 100) << colmap::cameraModelName(model);
        const Eigen::Vector2d normalized(0.2, -0.15);
        const Eigen::Vector2d p = undistortPoint(colmap::projectNormalized(cam, normalized), cam, k);
        EXPECT_NEAR(p.x(), k.fx * 0.2 + k.cx, 1e-6);
        EXPECT_NEAR(p.y(), k.fy * -0.15 + k.cy, 1e-6);
    }
}

namespace {
void writeVis(const fs::path& path, const std::vector<std::vector<uint32_t>>& lists) {
    std::ofstream out(path, std::ios::binary);
    const uint64_t n = lists.size();
    out.write(reinterpret_cast<const char*>(&n), 8);
    for (const auto& l : lists) {
        const uint32_t count = static_cast<uint32_t>(l.size());
        out.write(reinterpret_cast<const char*>(&count), 4);
        out.write(reinterpret_cast<const char*>(l.data()), static_cast<std::streamsize>(4 * l.size()));
    }
}
}  // namespace

TEST_F(Import, DensePointsWithVisibilityBecomeObservations) {
    fs::path dir = pipeline_test::makeTinyCapture("dense");
    fs::create_directories(dir / "dense");
    std::ofstream(dir / "dense" / "points.ply")
        << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
           "property float z\nproperty uchar red\nend_header\n0 0 2 7\n0.1 0.05 2.5 9\n";
    writeVis(dir / "dense" / "points.ply.vis", {{0, 1}, {1, 2}});
    auto capture = importCapture(dir, {});
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    EXPECT_EQ(capture->views[0].observations.size(), 1u);
    EXPECT_EQ(capture->views[1].observations.size(), 2u);
    EXPECT_EQ(capture->views[2].observations.size(), 1u);
    EXPECT_EQ(capture->pointCount, 2u);
    // The observation of point 1 in view 0 is its projection: (32, 24) + f * (x, y) / z.
    EXPECT_NEAR(capture->views[0].observations[0].pixel.x(), 32.0, 1e-9);
    ImportOptions noDense;
    noDense.useDense = false;
    EXPECT_TRUE(importCapture(dir, noDense)->views[1].observations.empty());

    // A visibility list naming an image that does not exist, and a truncated .vis.
    writeVis(dir / "dense" / "points.ply.vis", {{0, 7}, {1}});
    expectError(importCapture(dir, {}), "points.ply.vis", "image index 7");
    std::ofstream(dir / "dense" / "points.ply.vis", std::ios::binary) << "abc";
    expectError(importCapture(dir, {}), "points.ply.vis", "truncated");
    std::ofstream(dir / "dense" / "points.ply") << "ply\nformat ascii 1.0\nelement vertex 5\n"
                                                  "property float x\nend_header\n1\n";
    expectError(importCapture(dir, {}), "points.ply");
}

namespace {

struct ColouredPoint {
    Eigen::Vector3d position;
    std::array<int, 3> rgb;
};

// An ascii PLY with colours, and its .vis (default: every point in view 0 only).
void writeColouredCloud(const fs::path& ply, const std::vector<ColouredPoint>& points,
                        std::vector<std::vector<uint32_t>> lists = {}) {
    if (lists.empty()) lists.assign(points.size(), {0});
    std::ofstream out(ply);
    out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    for (const auto& p : points)
        out << p.position.x() << ' ' << p.position.y() << ' ' << p.position.z() << ' ' << p.rgb[0] << ' '
            << p.rgb[1] << ' ' << p.rgb[2] << '\n';
    writeVis(fs::path(ply.string() + ".vis"), lists);
}

std::vector<ColouredPoint> grid(double x0, double x1, double y0, double y1, double z, double step,
                                std::array<int, 3> rgb) {
    std::vector<ColouredPoint> out;
    for (double x = x0; x <= x1 + 1e-9; x += step)
        for (double y = y0; y <= y1 + 1e-9; y += step) out.push_back({Eigen::Vector3d(x, y, z), rgb});
    return out;
}

constexpr std::array<int, 3> kGrey{128, 128, 128};

// The tiny capture with every photo a uniform grey.
fs::path greyTinyCapture(const std::string& name) {
    fs::path dir = pipeline_test::makeTinyCapture(name);
    for (int v = 0; v < 3; ++v)
        cv::imwrite((dir / "images" / ("img" + std::to_string(v) + ".png")).string(),
                    cv::Mat(48, 64, CV_8UC3, cv::Scalar(128, 128, 128)));
    return dir;
}

// A grey square at depth 2, 0.2 x 0.3 (in view 2 it spans x = 18.5 .. 24.5 px).
std::vector<ColouredPoint> frontSurface() { return grid(-0.25, -0.05, -0.15, 0.15, 2, 0.02, kGrey); }

}  // namespace

// The tiny capture's three views look down +z from x = 0, 0.1, 0.2 (60 px focal length, 64x48),
// every photo a uniform grey, and every dense point is listed in view 0 alone. Views 1 and 2
// gain the points of the grey surface in front; not those of a surface behind it, of a
// surface of another colour, or a lone point.
TEST_F(Import, DensePointsJoinTheViewsWhereTheyAreTheFrontSurfaceOfThePhotosColour) {
    fs::path dir = greyTinyCapture("dense-visibility");
    std::vector<ColouredPoint> points = frontSurface();
    const size_t front = points.size();
    for (const auto& p : grid(-0.42, -0.38, -0.04, 0.04, 4, 0.01, kGrey)) points.push_back(p);  // behind it
    for (const auto& p : grid(0.05, 0.25, -0.15, 0.15, 2, 0.02, {250, 20, 20})) points.push_back(p);  // red
    points.push_back({Eigen::Vector3d(0.5, 0, 2), kGrey});  // alone
    fs::create_directories(dir / "dense");
    writeColouredCloud(dir / "dense" / "points.ply", points);

    auto capture = importCapture(dir, {});
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    EXPECT_EQ(capture->views[0].observations.size(), points.size());  // the listed ones, all in view 0
    for (size_t v : {1, 2}) {
        const auto& observations = capture->views[v].observations;
        ASSERT_EQ(observations.size(), front) << "view " << v;
        const uint64_t firstId = observations.front().pointId;
        for (size_t k = 0; k < front; ++k) {
            const PointObservation& o = observations[k];
            EXPECT_EQ(o.pointId, firstId + k);
            EXPECT_EQ(o.views, 1u);  // as its .vis lists it
            EXPECT_NEAR((*capture->views[v].camera.project(o.world) - o.pixel).norm(), 0, 1e-9);
            EXPECT_NEAR(o.world.z(), 2, 1e-6);
        }
    }

    // Each rule is what keeps its points out: without it, view 1 gains them too.
    const size_t behind = 45, red = 176;
    auto gainedWith = [&](auto change) {
        ImportOptions o;
        change(o.denseVisibility);
        return importCapture(dir, o)->views[1].observations.size() - front;
    };
    EXPECT_EQ(gainedWith([](DenseVisibilityOptions& o) { o.depthTolerance = 2; }), behind);
    EXPECT_EQ(gainedWith([](DenseVisibilityOptions& o) { o.colourTolerance = 1; }), red);
    EXPECT_EQ(gainedWith([](DenseVisibilityOptions& o) { o.minSupport = 1; }), 1u);

    // The same from any number of batches, and nothing when it is off or the PLY has no colour.
    ImportOptions oneViewAtATime;
    oneViewAtATime.denseVisibility.memoryBudget = 1;
    auto batched = importCapture(dir, oneViewAtATime);
    ASSERT_TRUE(batched.ok()) << batched.error().message;
    for (size_t v = 0; v < 3; ++v) {
        ASSERT_EQ(batched->views[v].observations.size(), capture->views[v].observations.size());
        for (size_t k = 0; k < batched->views[v].observations.size(); ++k)
            EXPECT_EQ(batched->views[v].observations[k].pointId, capture->views[v].observations[k].pointId);
    }
    ImportOptions off;
    off.denseVisibility.enabled = false;
    EXPECT_TRUE(importCapture(dir, off)->views[1].observations.empty());
    std::ofstream(dir / "dense" / "points.ply")
        << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n-0.1 0 2\n-0.12 0 2\n";
    writeVis(dir / "dense" / "points.ply.vis", {{0}, {0}});
    EXPECT_TRUE(importCapture(dir, {})->views[1].observations.empty());
}

// The same scene, but view 1's stereo matched the surface behind (it lists those points) and
// view 2's found the first two columns of the front surface. View 1 gains the whole front
// surface, which lies in front of what it saw; view 2 gains only the front surface's points
// two cells (8 px) or more from those it lists: near them the others would only repeat them.
TEST_F(Import, DensePointsAddOnlyWhatAViewsStereoLacks) {
    fs::path dir = greyTinyCapture("dense-visibility-lacks");
    std::vector<ColouredPoint> points = frontSurface();
    const size_t front = points.size();
    std::vector<std::vector<uint32_t>> lists(front, {0});
    std::set<int> listedColumns;  // cells (4 px) of view 2 that its listed points fall in
    for (size_t k = 0; k < front; ++k)
        if (points[k].position.x() < -0.22) {
            lists[k] = {0, 2};
            listedColumns.insert(static_cast<int>(std::floor((32 + 30 * (points[k].position.x() - 0.2)) / 4)));
        }
    const size_t listedIn2 = 32;
    for (const auto& p : grid(-0.42, -0.38, -0.04, 0.04, 4, 0.01, kGrey)) {
        points.push_back(p);
        lists.push_back({0, 1});
    }
    fs::create_directories(dir / "dense");
    writeColouredCloud(dir / "dense" / "points.ply", points, lists);

    auto capture = importCapture(dir, {});
    ASSERT_TRUE(capture.ok()) << capture.error().message;
    const auto& one = capture->views[1].observations;
    const size_t behind = points.size() - front;
    ASSERT_EQ(one.size(), behind + front);  // what it lists, then the front surface
    for (size_t k = 0; k < front; ++k) EXPECT_NEAR(one[behind + k].world.z(), 2, 1e-6);

    size_t expected = 0;
    for (size_t k = 0; k < front; ++k) {
        if (lists[k].size() > 1) continue;
        const int column = static_cast<int>(std::floor((32 + 30 * (points[k].position.x() - 0.2)) / 4));
        bool near = false;
        for (int c : listedColumns) near |= std::abs(column - c) <= 1;
        expected += !near;
    }
    const auto& two = capture->views[2].observations;
    EXPECT_GT(expected, 0u);
    EXPECT_LT(expected, front - listedIn2);
    ASSERT_EQ(two.size(), listedIn2 + expected);
    for (size_t k = listedIn2; k < two.size(); ++k) {
        const int column = static_cast<int>(std::floor(two[k].pixel.x() / 4));
        for (int c : listedColumns) EXPECT_GT(std::abs(column - c), 1) << "observation " << k;
    }
}
